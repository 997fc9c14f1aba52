#!/usr/bin/env bash
# Sets up (dependencies and a Release build in build/) and runs the default test
# suite: every test labelled unit or e2e. Long reproductions are excluded; run
# them with `ctest --test-dir build -L long`.
set -euo pipefail
cd "$(dirname "$0")/.."
WIPER_TEST_SETUP=1 scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" -LE long
