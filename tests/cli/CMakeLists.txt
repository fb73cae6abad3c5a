# SPDX-License-Identifier: Apache-2.0
add_executable(specula_cli_tests cli_test.cpp)
# OIIO writes the test images of the bad-texture cases.
target_link_libraries(specula_cli_tests PRIVATE GTest::gtest_main OpenImageIO::OpenImageIO specula_warnings)
target_compile_definitions(specula_cli_tests PRIVATE
  SPECULA_CLI="$<TARGET_FILE:specula_cli>"
  SPECULA_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(specula_cli_tests specula_cli specula_brilliance)
gtest_discover_tests(specula_cli_tests DISCOVERY_TIMEOUT 30)
