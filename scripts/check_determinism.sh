#!/usr/bin/env bash
# Runs every bundled scenario with two wiper programs (e.g. a Release and a
# Debug build of the same commit) and compares every output file byte for
# byte. Prints one line per scenario and exits non-zero on any difference.
#
#   scripts/check_determinism.sh build/wiper build-debug/wiper [OUT_DIR]
set -euo pipefail
first=${1:?usage: $0 WIPER_A WIPER_B [OUT_DIR]}
second=${2:?usage: $0 WIPER_A WIPER_B [OUT_DIR]}
out=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
for scenario in "$root"/scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  for side in a b; do
    program=$first
    [ "$side" = b ] && program=$second
    rm -rf "$out/$name-$side"
    # A lost puck (exit 3) is an outcome, and its records are compared too.
    "$program" run "$scenario" --out "$out/$name-$side" > /dev/null 2>&1 || [ $? -eq 3 ]
  done
  files=$(cd "$out/$name-a" && find . -type f | sort)
  differing=""
  for file in $files; do
    cmp -s "$out/$name-a/$file" "$out/$name-b/$file" || differing="$differing ${file#./}"
  done
  if [ -n "$differing" ]; then
    echo "$name: DIFFERENT:$differing"
    status=1
  else
    echo "$name: identical ($(echo "$files" | wc -l) files)"
  fi
done
exit $status
