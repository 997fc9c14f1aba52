#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (ASan + UBSan) in
# build-fuzz/ and runs each on its seed corpus (docs/reliability.md).
#
#   scripts/fuzz.sh                     every target, 600 s each
#   scripts/fuzz.sh scenario 60         one target (scenario, sweep, recording), 60 s
#   FUZZ_SECONDS=30 scripts/fuzz.sh     every target, 30 s each
#   scripts/fuzz.sh --replay            each corpus and every regression input once (a quick check)
#
# The corpus grows in build-fuzz/corpus/<target>/ (the seeds in
# tests/fuzz/corpus/<target>/ stay as committed). A crash, leak, timeout or
# broken promise leaves its input in build-fuzz/findings/<target>/ and makes
# the script fail; add such an input to tests/fuzz/regressions/<target>/ with
# its fix, so that --replay keeps checking it.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${WIPER_FUZZ_BUILD:-$root/build-fuzz}

# clang and its libFuzzer runtime, installed by the project's setup when missing.
WIPER_EXTRA_PACKAGES="clang libclang-rt-14-dev" WIPER_SKIP_BUILD=1 "$root/scripts/setup.sh" tests

replay=0
targets=(scenario sweep recording)
seconds=${FUZZ_SECONDS:-600}
if [ "${1:-}" = "--replay" ]; then
  replay=1
  shift
fi
if [ $# -ge 1 ]; then targets=("$1"); fi
if [ $# -ge 2 ]; then seconds=$2; fi

# The whole project instrumented for coverage and both sanitizers, so that
# the readers' code is fuzzed from inside; only the fuzzers link libFuzzer.
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=$(command -v ccache || true)
export CCACHE_BASEDIR=$root
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_CXX_FLAGS="$flags" -DWIPER_FUZZ=ON -DWIPER_BUILD_BENCH=OFF \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} >/dev/null
fi
fuzzers=()
for t in "${targets[@]}"; do fuzzers+=("fuzz_$t"); done
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target "${fuzzers[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
# The seeds: the committed corpus of each target, plus the project's own files of that kind.
seed_dirs() {
  case $1 in
    scenario) echo tests/fuzz/corpus/scenario scenarios tests/scenario/valid tests/scenario/malformed ;;
    sweep) echo tests/fuzz/corpus/sweep sweeps ;;
    *) echo "tests/fuzz/corpus/$1" ;;
  esac
}
for t in "${targets[@]}"; do
  read -r -a seeds <<<"$(seed_dirs "$t")"
  regressions=tests/fuzz/regressions/$t
  mkdir -p "$regressions"
  if [ "$replay" = 1 ]; then
    # Runs every input once: the seeds, the regressions, and what fuzzing found so far.
    inputs=("${seeds[@]}" "$regressions")
    [ -d "$build/corpus/$t" ] && inputs+=("$build/corpus/$t")
    echo "fuzz: replaying $t"
    "$build/tests/fuzz/fuzz_$t" -runs=0 "${inputs[@]}" 2>&1 | tail -n 3 || status=1
    continue
  fi
  corpus=$build/corpus/$t
  findings=$build/findings/$t
  mkdir -p "$corpus" "$findings"
  echo "fuzz: $t for $seconds s (corpus $corpus)"
  # -timeout: one input taking more than 10 s is a hang; -rss_limit_mb: more
  # than 2 GB is a finding too (an input that makes the reader allocate without bound).
  if ! "$build/tests/fuzz/fuzz_$t" "$corpus" "${seeds[@]}" "$regressions" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -artifact_prefix="$findings/" -print_final_stats=1 >"$build/fuzz-$t.log" 2>&1; then
    echo "fuzz: $t FAILED; see $build/fuzz-$t.log and $findings/" >&2
    status=1
  fi
  grep -E '^(stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+.*DONE)' "$build/fuzz-$t.log" || true
done
exit $status
