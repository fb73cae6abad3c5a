# SPDX-License-Identifier: Apache-2.0
# Sanitizer builds (README "Robustness"). SPECULA_SANITIZE lists the sanitizers every target is
# compiled and linked with, e.g. "address;undefined" (the build-asan tree of `./dev.sh test`) or
# "thread". Any finding aborts the process (no recovery), so a test with undefined behaviour
# fails instead of printing a line nobody reads.
set(SPECULA_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address;undefined")
if(SPECULA_SANITIZE)
  string(REPLACE ";" "," specula_sanitizers "${SPECULA_SANITIZE}")
  # Line tables only: reports get file:line at a fraction of full debug info's build time.
  add_compile_options(-fsanitize=${specula_sanitizers} -fno-omit-frame-pointer
    -fno-sanitize-recover=all -gline-tables-only)
  add_link_options(-fsanitize=${specula_sanitizers})
endif()

# libFuzzer targets (fuzz/): clang only, and meant for an address,undefined tree.
option(SPECULA_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(SPECULA_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SPECULA_BUILD_FUZZERS needs clang (-fsanitize=fuzzer); "
    "configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
