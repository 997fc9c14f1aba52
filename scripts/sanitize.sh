#!/usr/bin/env bash
# Builds the whole project with AddressSanitizer and UndefinedBehaviorSanitizer
# (g++, the same compiler as the Release build) in build-asan/ and runs the
# default test suite there (every test labelled unit or e2e), as
# scripts/test.sh does for the Release build. Any memory error, leak or
# undefined behaviour aborts the test that hit it, so a clean run is a pass.
#
#   scripts/sanitize.sh                 build + test
#   scripts/sanitize.sh -R Scenario     extra arguments go to ctest
#   WIPER_SANITIZE_BUILD=/tmp/asan scripts/sanitize.sh
#
# Prints the wall time of the build and of the tests (docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build=${WIPER_SANITIZE_BUILD:-$root/build-asan}
jobs=$(nproc 2>/dev/null || echo 2)

flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
launcher=$(command -v ccache || true)
export CCACHE_BASEDIR=$root
start=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ]; then
  # RelWithDebInfo: optimised like the real build (the tests stay fast enough),
  # with line numbers in the sanitizers' reports. Benchmarks are not tests.
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWIPER_WERROR=ON -DWIPER_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
    -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DCMAKE_MODULE_LINKER_FLAGS="$flags" \
    ${launcher:+-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher} >/dev/null
fi
cmake --build "$build" -j "$jobs"
built=$(date +%s)

# halt_on_error: the first report fails the test. Leak checking is on (the
# default on Linux): a leak fails the test program at its exit. Stacks are
# unwound by frame pointers (the default): the slow unwinder on every malloc
# (fast_unwind_on_malloc=0) deadlocks in libgcc's unwinder when llvmpipe's
# JIT allocates while registering its EH frames, which hangs the render tests.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
ctest --test-dir "$build" --output-on-failure -j "$jobs" -LE "long|cluster" "$@" || status=$?
done_at=$(date +%s)
echo "sanitize: build $((built - start)) s, tests $((done_at - built)) s, total $((done_at - start)) s (status $status)"
exit $status
