#!/usr/bin/env bash
# A one-node Slurm cluster on this machine (loopback only), its own munged,
# every file under one directory; scripts/cluster/slurm.conf.in is its
# configuration. Install the packages with `scripts/setup.sh cluster`.
#
#   scripts/local_slurm.sh start DIR [CPUS]   writes DIR/slurm.conf, starts munged,
#                                             slurmctld and slurmd, waits for the node
#   export SLURM_CONF=DIR/slurm.conf          then sbatch, squeue, scontrol as usual
#   scripts/local_slurm.sh stop DIR           stops the daemons it started (DIR/pids)
#
#   WIPER_SLURM_PORT=16817   slurmctld's port (slurmd's is the next one)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
action=${1:?usage: local_slurm.sh start|stop DIR [CPUS]}
dir=${2:?usage: local_slurm.sh start|stop DIR [CPUS]}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

stop() {
  [ -f "$dir/pids" ] || return 0
  # Each pid the start recorded, newest first; only those.
  local pids
  pids=$(tac "$dir/pids")
  for pid in $pids; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in $pids; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
  done
  rm -f "$dir/pids"
}

if [ "$action" = stop ]; then
  stop
  exit 0
fi
[ "$action" = start ] || { echo "local_slurm: unknown action '$action' (start or stop)" >&2; exit 2; }
for program in munged slurmctld slurmd sinfo; do
  command -v "$program" >/dev/null || { echo "local_slurm: $program is missing: scripts/setup.sh cluster" >&2; exit 1; }
done
[ ! -f "$dir/pids" ] || { echo "local_slurm: $dir/pids exists: already started? (local_slurm.sh stop $dir)" >&2; exit 1; }

cpus=${3:-$(nproc)}
port=${WIPER_SLURM_PORT:-16817}
host=$(hostname -s)
mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/logs"
chmod 700 "$dir/munge"
: > "$dir/plugstack.conf"
sed -e "s|@DIR@|$dir|g" -e "s|@HOST@|$host|g" -e "s|@NODE@|wiper-node|g" -e "s|@CPUS@|$cpus|g" \
    -e "s|@USER@|$(id -un)|g" -e "s|@CTLD_PORT@|$port|g" -e "s|@SLURMD_PORT@|$((port + 1))|g" \
    "$here/cluster/slurm.conf.in" > "$dir/slurm.conf"
export SLURM_CONF=$dir/slurm.conf

# A fresh key for this cluster only.
head -c 1024 /dev/urandom > "$dir/munge/munge.key"
chmod 400 "$dir/munge/munge.key"
trap 'stop' ERR
# Each daemon in the foreground of its own background process: its pid is $!.
# --force: munged refuses to run as root otherwise.
setsid munged --foreground --force --socket="$dir/munge/munge.socket.2" --key-file="$dir/munge/munge.key" \
  --log-file="$dir/munge/munged.log" --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" \
  < /dev/null > "$dir/munge/stdout.log" 2>&1 &
echo $! >> "$dir/pids"
for _ in $(seq 50); do [ -S "$dir/munge/munge.socket.2" ] && break; sleep 0.1; done
[ -S "$dir/munge/munge.socket.2" ] || { echo "local_slurm: munged did not start ($dir/munge/munged.log)" >&2; exit 1; }
# -i: start afresh, ignoring any state a previous cluster left.
setsid slurmctld -D -i -f "$dir/slurm.conf" < /dev/null > "$dir/slurmctld.stdout" 2>&1 &
echo $! >> "$dir/pids"
setsid slurmd -D -N wiper-node -f "$dir/slurm.conf" < /dev/null > "$dir/slurmd.stdout" 2>&1 &
echo $! >> "$dir/pids"
for _ in $(seq 300); do
  state=$(sinfo -h -n wiper-node -o %T 2>/dev/null || true)
  [ "$state" = idle ] && exit 0
  sleep 0.2
done
echo "local_slurm: the node did not come up (state '${state:-}'; $dir/slurmctld.log, $dir/slurmd.log)" >&2
exit 1
