# SPDX-License-Identifier: Apache-2.0
add_executable(specula_integration_tests integration_test.cpp fuzz_regressions_test.cpp
  layered_identity_test.cpp)
target_link_libraries(specula_integration_tests PRIVATE GTest::gtest_main specula_validate specula_warnings)
target_compile_definitions(specula_integration_tests PRIVATE
  SPECULA_SUITE_DIR="${PROJECT_SOURCE_DIR}/validation/suite"
  SPECULA_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions"
  SPECULA_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins"
  SPECULA_NOT_A_PLUGIN="$<TARGET_FILE:specula_materials>")
target_include_directories(specula_integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(specula_integration_tests specula_brilliance)
# Listing the tests loads OIIO and OCIO: seconds on a loaded machine, past the 5 s default.
gtest_discover_tests(specula_integration_tests DISCOVERY_TIMEOUT 30)

# The bundled suite, end to end: both renderers, comparisons, report. Exit 0 = all pass.
add_test(NAME validate_suite
  COMMAND specula_cli validate --out ${CMAKE_BINARY_DIR}/validation-ctest)
# COST: the longest tests start first under ctest -j, also in a fresh tree that has no
# timings of its own yet (the sanitizer trees of a clean clone), instead of last, alone.
set_tests_properties(validate_suite PROPERTIES TIMEOUT 600 COST 200)
# The same suite with every skip switched off must meet the same references
# (docs/contributing.md habit 6).
add_test(NAME validate_suite_unspecialized
  COMMAND specula_cli validate --no-specialize --out ${CMAKE_BINARY_DIR}/validation-ctest-unspecialized)
set_tests_properties(validate_suite_unspecialized PROPERTIES TIMEOUT 600 COST 200)

add_test(NAME example_author_scene
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:author_scene> -DOUT=${CMAKE_BINARY_DIR}/example-ctest
  -P ${CMAKE_CURRENT_SOURCE_DIR}/run_example.cmake)

add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${PROJECT_SOURCE_DIR}
  -DWORK=${CMAKE_BINARY_DIR}/install-ctest -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 900 COST 20)

add_test(NAME plugins_doc_current
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:specula_cli> -DDOC=${PROJECT_SOURCE_DIR}/docs/plugins.md
  -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_current.cmake)
