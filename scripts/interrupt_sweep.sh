#!/usr/bin/env bash
# Kills a running sweep with SIGKILL at random moments, resumes it each time,
# and checks that the merged result is byte-identical to an uninterrupted run
# of the same sweep, with every cell written exactly once (docs/reliability.md).
#
#   scripts/interrupt_sweep.sh SWEEP.yaml [KILLS] [OUT_DIR] [SEED]
#   e.g. scripts/interrupt_sweep.sh sweeps/fig_6_5_physics.yaml 20 /tmp/interrupt 1
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
wiper=${WIPER:-$root/build/wiper}
sweep=${1:?usage: $0 SWEEP.yaml [KILLS] [OUT_DIR] [SEED]}
kills=${2:-20}
out=${3:-$(mktemp -d)}
RANDOM=${4:-1}  # the kill moments are reproducible for a seed
rm -rf "$out/reference" "$out/interrupted"
mkdir -p "$out"

"$wiper" sweep "$sweep" --out "$out/reference" --jobs 2 --no-plot > /dev/null

done_kills=0
for ((i = 1; i <= kills; i++)); do
  # Its own process group, so that the kill reaches the sweep and its cells.
  setsid "$wiper" sweep "$sweep" --out "$out/interrupted" --jobs 2 --no-plot > /dev/null 2>&1 &
  pid=$!
  sleep "0.$((RANDOM % 9 + 1))"
  if ! kill -0 "$pid" 2>/dev/null; then
    wait "$pid" || true
    break  # it finished before this kill: nothing left to interrupt
  fi
  kill -KILL -- "-$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  done_kills=$i
  cells=$( (find "$out/interrupted/cells" -name "*.json" 2>/dev/null || true) | wc -l)
  echo "kill $i: $cells cells written"
done
"$wiper" sweep "$sweep" --out "$out/interrupted" --jobs 2 --no-plot > /dev/null

status=0
for file in sweep.csv sweep.json; do
  if cmp -s "$out/reference/$file" "$out/interrupted/$file"; then
    echo "$file: identical"
  else
    echo "$file: DIFFERENT"
    status=1
  fi
done
expected=$(find "$out/reference/cells" -name '*.json' | wc -l)
written=$(find "$out/interrupted/cells" -name '*.json' | wc -l)
leftovers=$(find "$out/interrupted" -name '*.partial*' | wc -l)
# A cell in flight at a kill may leave its temporary (cells/N.json.partial.PID):
# never read, never merged, overwritten by the cell's next writer.
echo "$done_kills kills; cells: $written of $expected; temporaries of killed writers left: $leftovers"
[ "$written" -eq "$expected" ] || status=1
exit $status
