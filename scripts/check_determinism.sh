#!/usr/bin/env bash
# Runs the same work with two wiper programs and compares every output file
# byte for byte: every bundled scenario (`wiper run`), `wiper compare` on its
# bundled scenario, and a small sweep on the map and on the physics. Use it
# for two builds of one commit (Release against Debug), or for the builds
# before and after a refactor, which must not change a byte.
#
#   scripts/check_determinism.sh WIPER_A WIPER_B [OUT_DIR]
#   scripts/check_determinism.sh build-before/wiper build/wiper
#
# Prints one line per piece of work, naming the files that differ and those
# that only one side wrote (an output that gains a file on purpose), and exits
# non-zero on any difference in a file both wrote.
set -euo pipefail
first=${1:?usage: $0 WIPER_A WIPER_B [OUT_DIR]}
second=${2:?usage: $0 WIPER_A WIPER_B [OUT_DIR]}
out=${3:-$(mktemp -d)}
root=$(cd "$(dirname "$0")/.." && pwd)
status=0

# compare_dirs NAME: every file of $out/NAME-a against $out/NAME-b.
compare_dirs() {
  local name=$1 a="$out/$1-a" b="$out/$1-b" differing="" only="" file
  local files
  files=$( (cd "$a" && find . -type f; cd "$b" && find . -type f) | sort -u)
  for file in $files; do
    if [ ! -f "$a/$file" ] || [ ! -f "$b/$file" ]; then
      only="$only ${file#./}"
    elif ! cmp -s "$a/$file" "$b/$file"; then
      differing="$differing ${file#./}"
    fi
  done
  local count
  count=$(echo "$files" | wc -l)
  if [ -n "$differing" ]; then
    echo "$name: DIFFERENT:$differing${only:+ (only one side:$only)}"
    status=1
  else
    echo "$name: identical ($count files${only:+; only one side:$only})"
  fi
}

# run_both NAME COMMAND...: the command with each program, into $out/NAME-a|b
# (the word OUT in the command stands for that directory). Exit 3 (a lost
# puck) is an outcome, and its records are compared too.
run_both() {
  local name=$1 side program
  shift
  for side in a b; do
    program=$first
    [ "$side" = b ] && program=$second
    rm -rf "${out:?}/$name-$side"
    local args=() word code=0
    for word in "$@"; do args+=("${word//OUT/$out/$name-$side}"); done
    "$program" "${args[@]}" > /dev/null 2>&1 || code=$?
    eval "code_$side=$code"
  done
  # 0 and 3 (a lost puck) are outcomes; any other exit means the program
  # refused or failed (a scenario newer than one of the two programs).
  if [ "$code_a" != "$code_b" ] || { [ "$code_a" != 0 ] && [ "$code_a" != 3 ]; }; then
    echo "$name: NOT COMPARED: exit $code_a against $code_b"
    [ "$code_a" = "$code_b" ] || status=1
    return
  fi
  compare_dirs "$name"
}

for scenario in "$root"/scenarios/*.yaml; do
  run_both "$(basename "$scenario" .yaml)" run "$scenario" --out OUT
done

run_both compare compare "$root/scenarios/compare_period_one_ideal.yaml" --out OUT

# A small sweep on each backend: 3 x 3 cells of Fig. 6.5's, 30 impacts each.
for backend in map physics; do
  sweep="$out/small_sweep_$backend.yaml"
  base=fig_6_5_map.yaml
  [ "$backend" = physics ] && base=fig_6_5_physics.yaml
  sed -e 's/count: [0-9]*/count: 3/' -e '/^  stop.impacts:/d' \
      -e "s|^base: \(.*\)|base: $root/sweeps/\1|" "$root/sweeps/$base" > "$sweep"
  if grep -q '^set:' "$sweep"; then
    sed -i 's/^set:/set:\n  stop.impacts: 30/' "$sweep"
  else
    printf 'set:\n  stop.impacts: 30\n' >> "$sweep"
  fi
  run_both "sweep-$backend" sweep "$sweep" --out OUT --jobs 1
done
exit $status
