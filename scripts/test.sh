#!/usr/bin/env bash
# Sets up (the tests' dependencies too, and a Release build of everything in
# build/: tests and benchmarks) and runs the default test suite: every test
# labelled unit or e2e. Long reproductions and the Slurm cluster are excluded;
# run them with `ctest --test-dir build -L long` (or -L cluster).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh tests
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" -LE "long|cluster"
