#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Quick start, in one script. Each command installs the missing Debian packages (only
# when absent), configures and builds (CMake, Release, build/), then:
#   ./dev.sh validate [specula validate options]   the main job: the bundled validation suite
#   ./dev.sh test [ctest options]                  every test (this is what .ci/run calls)
#   ./dev.sh build                                 just the set-up and build
# Running it again is fast: packages are checked, not reinstalled; the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make pkg-config clang-format
  povray chromium
  libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools
  libopenexr-dev libimath-dev libglm-dev
  libembree-dev libtbb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libtinyobjloader-dev
  locales
)

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "dev.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get install -y --no-install-recommends "${missing[@]}" ||
    { $sudo apt-get update && $sudo apt-get install -y --no-install-recommends "${missing[@]}"; }
}

# A locale with a decimal comma, so the test that SDL numbers ignore the locale really runs.
ensure_test_locale() {
  locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$' && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo localedef -i de_DE -f UTF-8 de_DE.UTF-8 2>/dev/null ||
    echo "dev.sh: could not generate de_DE.UTF-8; the locale test will be skipped" >&2
}

build() {
  install_missing
  # Configure once; later runs let the existing build tree regenerate itself if needed.
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j"$(nproc)"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  validate) build; exec build/bin/specula validate "$@" ;;
  test) build; ensure_test_locale; exec ctest --test-dir build --output-on-failure -j"$(nproc)" "$@" ;;
  build) build ;;
  *) echo "usage: ./dev.sh validate|test|build [args]" >&2; exit 2 ;;
esac
