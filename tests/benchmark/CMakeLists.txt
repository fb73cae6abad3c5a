# SPDX-License-Identifier: Apache-2.0
# `specula bench` for real on a tiny configuration (two scenes at 48x27, 1 and 4 spp, one repetition: a few
# seconds, no time thresholds), its page in headless Chromium, and the benchmark's pieces.
# One ctest test: its cases share the run.
add_executable(specula_bench_tests bench_test.cpp bench_front_test.cpp)
target_link_libraries(specula_bench_tests PRIVATE
  Specula::benchmark
  nlohmann_json::nlohmann_json
  specula_test_main
  Specula::warnings
)
target_compile_definitions(specula_bench_tests PRIVATE
  SPECULA_CLI="$<TARGET_FILE:specula_cli>"
  SPECULA_BENCH_SUITE="${PROJECT_SOURCE_DIR}/bench/scenes"
  SPECULA_BENCH_TEST_OUT="${CMAKE_BINARY_DIR}/bench-test")
target_include_directories(specula_bench_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(specula_bench_tests specula_cli)
add_test(NAME bench_quick COMMAND specula_bench_tests)
set_tests_properties(bench_quick PROPERTIES TIMEOUT 300 COST 50)
