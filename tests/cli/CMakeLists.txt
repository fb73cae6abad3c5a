# SPDX-License-Identifier: Apache-2.0
add_executable(specula_cli_tests cli_test.cpp hostile_input_test.cpp import_cli_test.cpp
  long_work_test.cpp messages_test.cpp povray_faults_test.cpp)
# OIIO writes the test images of the bad-texture cases; the fault tests read report.json.
target_link_libraries(specula_cli_tests PRIVATE specula_test_main OpenImageIO::OpenImageIO
  nlohmann_json::nlohmann_json specula_warnings)
target_compile_definitions(specula_cli_tests PRIVATE
  SPECULA_CLI="$<TARGET_FILE:specula_cli>"
  SPECULA_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
  SPECULA_REPORT_SUITE="${PROJECT_SOURCE_DIR}/tests/report/report_suite")
target_include_directories(specula_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(specula_cli_tests specula_cli specula_brilliance)
gtest_discover_tests(specula_cli_tests DISCOVERY_TIMEOUT 30)
