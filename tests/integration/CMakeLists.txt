# SPDX-License-Identifier: Apache-2.0
add_executable(specula_integration_tests integration_test.cpp fuzz_regressions_test.cpp
  layered_identity_test.cpp round_trip_test.cpp)
target_link_libraries(specula_integration_tests PRIVATE specula_test_main specula_validate specula_warnings)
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

# POV-Ray's own library, a fixed sample of items from every file and every feature they use
# (finishes, metals, golds, glass interiors with dispersion and caustics, marble, agate, layered
# woods with patterned transparency, granite with crand, crackle), imported and judged against
# POV-Ray rendering the original include files. The full run is in docs/povray-import.md.
find_path(SPECULA_TEST_POVRAY_INCLUDES colors.inc PATHS /usr/share/povray-3.7/include NO_DEFAULT_PATH)
if(SPECULA_TEST_POVRAY_INCLUDES)
  set(items Phong_Glossy T_Chrome_4D T_Brass_3C T_Gold_5C F_Glass7 I_Glass_Dispersion1
    I_Glass_Caustics2 T_Green_Glass Jade Candy_Cane Sapphire_Agate DMFWood6 T_Wood33 T_Wood1
    T_Grnt27 T_Grnt20a T_Stone25)
  set(item_args)
  foreach(i IN LISTS items)
    list(APPEND item_args --library-item ${i})
  endforeach()
  add_test(NAME validate_library_sample
    COMMAND specula_cli validate --library finish.inc --library metals.inc --library golds.inc
    --library glass.inc --library glass_old.inc --library textures.inc --library woods.inc
    --library stones1.inc --library stones2.inc --library-header colors.inc ${item_args}
    --jobs 2 --out ${CMAKE_BINARY_DIR}/validation-library-ctest)
  set_tests_properties(validate_library_sample PROPERTIES TIMEOUT 600 COST 100)
endif()

# Validating one material from a program: native against POV-Ray, exit 0 when they agree.
add_test(NAME example_validate_material
  COMMAND validate_material ${CMAKE_BINARY_DIR}/example-validate-ctest)
set_tests_properties(example_validate_material PROPERTIES TIMEOUT 120)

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

# `specula check-plugin` passes every built-in plugin but lambert (whose crand darkens on
# purpose, below zero: the checks flag it, as they would a plugin that did so by mistake) and
# the brilliance example; the install test sees it fail on a broken plugin.
foreach(p ambient blinn_phong emission mirror phong transparent point spot area directional
    warn_spot fog ground_fog)
  add_test(NAME check_plugin_${p}
    COMMAND $<TARGET_FILE:specula_cli> check-plugin ${p} --count 5000)
  set_tests_properties(check_plugin_${p} PROPERTIES
    PASS_REGULAR_EXPRESSION "${p}: 5000 configurations \\(seed 20261216\\), every property holds")
endforeach()
add_test(NAME check_plugin_brilliant_diffuse
  COMMAND $<TARGET_FILE:specula_cli> check-plugin brilliant_diffuse
  --plugin-path ${CMAKE_BINARY_DIR}/plugins --count 5000)
set_tests_properties(check_plugin_brilliant_diffuse PROPERTIES
  PASS_REGULAR_EXPRESSION "term brilliant_diffuse: 5000 configurations \\(seed 20261216\\), every property holds")
