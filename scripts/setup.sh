#!/usr/bin/env bash
# Installs the project's dependencies from Debian's packages (idempotent: a no-op
# when everything is present) and configures and builds the project in build/.
#
#   scripts/setup.sh            install + configure + build (Release)
#   WIPER_BUILD_TYPE=Debug scripts/setup.sh
#   WIPER_SKIP_BUILD=1 scripts/setup.sh   install only
#   WIPER_TEST_SETUP=1 scripts/setup.sh   also the test-only packages (scripts/test.sh sets it)
#   WIPER_EXTRA_PACKAGES="clang libclang-rt-14-dev" WIPER_SKIP_BUILD=1 scripts/setup.sh
#                               also these (scripts/fuzz.sh and sanitize.sh ask for clang)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox parallel
  libbullet-dev libbullet-extras-dev libassimp-dev libosmesa6-dev libpng-dev ffmpeg
)
# Needed by the tests only, not by the main job: the report's browser test
# (tests/html_report/report_browser_test.cc) drives headless Chromium.
test_packages=(chromium)
if [ "${WIPER_TEST_SETUP:-0}" = 1 ]; then packages+=("${test_packages[@]}"); fi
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

build_type=${WIPER_BUILD_TYPE:-Release}
jobs=$(nproc 2>/dev/null || echo 2)
# Warnings are errors in the project's own code (never in dependencies).
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" -DWIPER_WERROR=ON >/dev/null
cmake --build build -j "$jobs"
