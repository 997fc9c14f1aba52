#!/usr/bin/env bash
# Installs the project's dependencies from Debian's packages (idempotent: a no-op
# when everything is present) and configures and builds the project in build/.
#
#   scripts/setup.sh            the main job: its packages, then only the wiper
#                               program and what installs with it (Release;
#                               target installable: cmake --install build)
#   scripts/setup.sh tests      also the tests' packages; configures the tests and
#                               benchmarks on and builds everything (scripts/test.sh)
#   scripts/setup.sh cluster    also Slurm and munge, install only: the one-node
#                               cluster of tests/cluster (docs/sweeps.md)
#   WIPER_BUILD_TYPE=Debug scripts/setup.sh
#   WIPER_SKIP_BUILD=1 scripts/setup.sh tests   install only
#   WIPER_EXTRA_PACKAGES="clang libclang-rt-14-dev" WIPER_SKIP_BUILD=1 scripts/setup.sh tests
#                               also these (scripts/fuzz.sh and sanitize.sh ask for clang)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-main}
case "$mode" in
  main | tests | cluster) ;;
  *)
    echo "usage: scripts/setup.sh [main|tests|cluster]" >&2
    exit 2
    ;;
esac

# What `wiper run ... --video` needs: the compiler and build tools, the
# libraries the program links, gnuplot for a run's plots, ffmpeg for its video.
main_packages=(
  cmake g++ make pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  gnuplot-nox
  libbullet-dev libbullet-extras-dev libassimp-dev libosmesa6-dev libpng-dev ffmpeg
)
# What only the tests and benchmarks need (scripts/test.sh), one package a line;
# chromium drives the report's browser test (tests/html_report/). The full
# build also makes the Python module `wiper` when pybind11 is found
# (docs/python.md): pybind11-dev and python3-dev build it, python3-numpy runs
# it and its tests (the main job builds only the program and needs none).
# dpkg-dev (dpkg-shlibdeps) and file let `cpack -G DEB` find the package's
# Depends (tests/install, label long).
test_packages=(
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  parallel
  chromium
  pybind11-dev
  python3-dev
  python3-numpy
  dpkg-dev
  file
)
# The one-node Slurm cluster that tests scripts/sweep_slurm.sh (label cluster).
cluster_packages=(
  slurm-wlm
  munge
)

packages=("${main_packages[@]}")
[ "$mode" = main ] || packages+=("${test_packages[@]}")
[ "$mode" = cluster ] && packages+=("${cluster_packages[@]}")
# shellcheck disable=SC2206  # a space-separated list, split on purpose
packages+=(${WIPER_EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  # Another apt may hold the lock on a fresh machine: wait for it instead of failing.
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
  "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}"
fi

[ "${WIPER_SKIP_BUILD:-0}" = 1 ] && exit 0
[ "$mode" = cluster ] && exit 0

build_type=${WIPER_BUILD_TYPE:-Release}
jobs=$(nproc 2>/dev/null || echo 2)
# Warnings are errors in the project's own code (never in dependencies).
configure=(cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" -DWIPER_WERROR=ON)
if [ "$mode" = tests ]; then
  "${configure[@]}" -DWIPER_BUILD_TESTS=ON -DWIPER_BUILD_BENCH=ON -DWIPER_REQUIRE_PYTHON_MODULE=ON >/dev/null
  cmake --build build -j "$jobs"
else
  # A fresh build directory is configured without the tests and benchmarks (so
  # that GoogleTest and Google Benchmark need not be installed); one that
  # scripts/test.sh configured keeps them, and only the program is rebuilt
  # (with what installs beside it).
  [ -f build/CMakeCache.txt ] || configure+=(-DWIPER_BUILD_TESTS=OFF -DWIPER_BUILD_BENCH=OFF)
  "${configure[@]}" >/dev/null
  cmake --build build -j "$jobs" --target installable
fi
