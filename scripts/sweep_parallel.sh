#!/usr/bin/env bash
# Runs a sweep as N shards under GNU parallel on one machine, then merges them.
# Each shard is an independent `wiper sweep --shard I/N --jobs 1`; all write
# their cells into the same directory (one file per cell, written atomically),
# so a shard killed midway is simply run again: it skips its finished cells.
#
#   scripts/sweep_parallel.sh SWEEP.yaml OUT_DIR [SHARDS] [WIPER]
#     SHARDS  default: the number of cores
#     WIPER   default: build/wiper
set -euo pipefail
sweep=${1:?usage: sweep_parallel.sh SWEEP.yaml OUT_DIR [SHARDS] [WIPER]}
out=${2:?usage: sweep_parallel.sh SWEEP.yaml OUT_DIR [SHARDS] [WIPER]}
shards=${3:-$(nproc 2>/dev/null || echo 2)}
wiper=${4:-build/wiper}
command -v parallel >/dev/null || { echo "sweep_parallel: GNU parallel is not installed (apt-get install parallel)" >&2; exit 1; }

# --halt now,fail=1: one failing shard stops the others (their finished cells stay).
seq 1 "$shards" | parallel --will-cite --halt now,fail=1 -j "$shards" \
  "$wiper" sweep "$sweep" --out "$out" --shard "{}/$shards" --jobs 1 --no-plot
"$wiper" sweep merge "$sweep" --out "$out"
