# SPDX-License-Identifier: Apache-2.0
# specula_report_tests: unit tests of the report (HTML, JSON, viewer data, compare, merge).
include(GoogleTest)
add_executable(specula_report_tests
  report_compare_test.cpp
  report_merge_test.cpp
  report_test.cpp
  report_viewer_test.cpp
)
target_link_libraries(specula_report_tests PRIVATE
  Specula::report
  OpenImageIO::OpenImageIO
  Imath::Imath
  specula_test_main
  Specula::warnings
)
target_include_directories(specula_report_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
gtest_discover_tests(specula_report_tests DISCOVERY_TIMEOUT 30)

# The report in a real browser (headless Chromium) after real `specula validate` runs on a
# two-case test suite. One ctest test: its cases share the runs.
add_executable(specula_report_browser_tests report_browser_test.cpp)
target_link_libraries(specula_report_browser_tests PRIVATE
  Specula::report
  nlohmann_json::nlohmann_json
  specula_test_main
  Specula::warnings
)
target_compile_definitions(specula_report_browser_tests PRIVATE
  SPECULA_CLI="$<TARGET_FILE:specula_cli>"
  SPECULA_REPORT_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/report_suite"
  SPECULA_REPORT_SELFTEST_JS="${CMAKE_CURRENT_SOURCE_DIR}/report_selftest.js"
  SPECULA_REPORT_TEST_OUT="${CMAKE_BINARY_DIR}/report-browser-test")
target_include_directories(specula_report_browser_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(specula_report_browser_tests specula_cli)
add_test(NAME report_in_browser COMMAND specula_report_browser_tests)
set_tests_properties(report_in_browser PROPERTIES TIMEOUT 300 COST 60)

# Scale-out end to end: `validate --jobs 2` against two `--shard` runs joined by
# `report merge`, on the two-case report suite (a few seconds).
add_executable(specula_shard_merge_tests shard_merge_test.cpp)
target_link_libraries(specula_shard_merge_tests PRIVATE
  nlohmann_json::nlohmann_json
  specula_test_main
  Specula::warnings
)
target_include_directories(specula_shard_merge_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(specula_shard_merge_tests PRIVATE
  SPECULA_CLI="$<TARGET_FILE:specula_cli>"
  SPECULA_REPORT_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/report_suite"
  SPECULA_SHARD_TEST_OUT="${CMAKE_BINARY_DIR}/shard-merge-test")
add_dependencies(specula_shard_merge_tests specula_cli)
gtest_discover_tests(specula_shard_merge_tests DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 120
  RUN_SERIAL TRUE)
