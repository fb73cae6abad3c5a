#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Quick start, in one script. Each command installs the missing Debian packages (only
# when absent), configures and builds (CMake, Release, build/), then:
#   ./dev.sh validate [specula validate options]   the main job: the bundled validation suite
#                                                  (builds the `specula` command alone)
#   ./dev.sh test [ctest options]                  every test (this is what .ci/run calls): the
#                                                  Release tree, the ASan+UBSan tree, then the
#                                                  TSan renders
#   ./dev.sh sanitize [ctest options]              only the sanitizer trees (build-asan: clang,
#                                                  ASan+UBSan, the libFuzzer runs; build-tsan;
#                                                  README "Robustness")
#   ./dev.sh build                                 just the set-up and build
# Running it again is fast: packages are checked, not reinstalled; the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(
  cmake g++ make pkg-config clang-format
  clang libclang-rt-dev llvm ccache
  povray povray-includes chromium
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

# ccache for every tree: the sanitizer trees repeat the Release tree's sources, and a clean
# clone anywhere on the machine reuses earlier builds (paths are hashed relative to the clone).
# The sanitizer trees carry line tables, for which ccache would also hash the build folder;
# NOHASHDIR lets a clone elsewhere hit (its reports then name the first clone's paths, with the
# same lines). CCACHE_DISABLE=1 gives a cold build.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR-1}"

# build [target...]: every target, or only those named (validate needs the command alone:
# the tests and benchmarks wait for ./dev.sh test).
build() {
  install_missing
  # Configure once; later runs let the existing build tree regenerate itself if needed.
  [ -f build/CMakeCache.txt ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache
  if [ $# -gt 0 ]; then
    cmake --build build -j"$(nproc)" --target "$@"
  else
    cmake --build build -j"$(nproc)"
  fi
}

# The sanitizer tree: every library and test compiled by clang with AddressSanitizer and
# UndefinedBehaviorSanitizer (any finding aborts), plus the libFuzzer targets. ccache, since it
# repeats the Release tree's sources.
sanitize_build() {
  [ -f build-asan/CMakeCache.txt ] || cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    "-DSPECULA_SANITIZE=address;undefined" -DSPECULA_BUILD_FUZZERS=ON \
    -DSPECULA_FUZZ_SECONDS="${SPECULA_FUZZ_SECONDS:-30}" -DSPECULA_BUILD_BENCHMARKS=OFF
  sanitizer_env
  cmake --build build-asan -j"$(nproc)"
}

# Findings fail loudly, with stacks; each suppression in tests/sanitizers/ says why.
sanitizer_env() {
  export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
}

# Not run in the sanitizer tree, each also run by the Release tree:
# - clang_format: the sources, not the code;
# - install_and_find_package: it builds a consumer without -fsanitize, which cannot link the
#   sanitized libraries;
# - report_in_browser: Chromium loading the report; its time is Chromium's, and the report
#   writer runs under ASan in the validation tests.
SANITIZE_SKIP='^(clang_format|install_and_find_package|report_in_browser)$'

# The renderer under ThreadSanitizer (build-tsan): only what one multi-threaded render needs
# is built (tests/sanitizers/), then rendered on four threads.
tsan_test() {
  [ -f build-tsan/CMakeCache.txt ] || cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    -DSPECULA_SANITIZE=thread -DSPECULA_BUILD_BENCHMARKS=OFF
  cmake --build build-tsan -j"$(nproc)" --target specula_tsan_render specula_tsan_tiles || return $?
  ctest --test-dir build-tsan --output-on-failure -R '^tsan_'
}

asan_test() {
  sanitize_build || return $?
  # The fuzz tests once built but were never registered (their directory came before
  # enable_testing()): a tree without all four is a failure, not a quiet pass.
  if ! ctest --test-dir build-asan -N -R '^fuzz_' | grep -q 'Total Tests: 4$'; then
    echo "dev.sh: build-asan lists no four fuzz_ tests (fuzz/CMakeLists.txt)" >&2
    return 1
  fi
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E "$SANITIZE_SKIP" "$@"
}

sanitize_test() {
  local rc=0
  asan_test "$@" || rc=$?
  tsan_test || rc=$?
  return "$rc"
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  validate) build specula_cli; exec build/bin/specula validate "$@" ;;
  test)
    build
    ensure_test_locale
    # Every tree runs even when one fails, so one CI run reports every failure.
    rc=0
    ctest --test-dir build --output-on-failure -j"$(nproc)" "$@" || rc=$?
    sanitize_test "$@" || rc=$?
    exit "$rc"
    ;;
  sanitize) install_missing; ensure_test_locale; sanitize_test "$@" ;;
  build) build ;;
  *) echo "usage: ./dev.sh validate|test|sanitize|build [args]" >&2; exit 2 ;;
esac
