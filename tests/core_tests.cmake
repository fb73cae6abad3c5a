# SPDX-License-Identifier: Apache-2.0
# specula_core_tests: unit tests of the scene model, the built-in plugins, the JSON loader,
# the POV-Ray translator and the native renderer. Included from tests/CMakeLists.txt, so
# CMAKE_CURRENT_SOURCE_DIR is tests/ and SPECULA_TEST_DIR locates the golden files.
include(GoogleTest)
add_executable(specula_core_tests
  ${CMAKE_CURRENT_LIST_DIR}/materials/params_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/terms_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/lights_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/optics_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/camera_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/builder_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/transform_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/pattern_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/shape_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/binding_builder_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/doc_block_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/noise_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/image_mapping_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/environment_mapping_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/bump_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/materials/mesh_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/scene_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/string_params_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/binding_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/hostile_json_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/numeric_range_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/sdl_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/conventions_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/export_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/pattern_export_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/procedural_export_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/povray_parse_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/lambert_sphere_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/packets_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/facets_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/lights_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/differentials_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/plan_needs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/procedural_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/extreme_render_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/resource_bounds_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/environment_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/scan_interp_test.cpp
)
target_link_libraries(specula_core_tests PRIVATE
  GTest::gtest_main
  specula_materials
  specula_sceneio
  specula_translator
  specula_renderer
  specula_validation
  specula_warnings
  nlohmann_json::nlohmann_json
)
target_compile_definitions(specula_core_tests PRIVATE SPECULA_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# tests/ itself, for the shared helpers in tests/support/.
target_include_directories(specula_core_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
gtest_discover_tests(specula_core_tests DISCOVERY_TIMEOUT 30)
