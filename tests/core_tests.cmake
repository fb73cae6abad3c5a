# SPDX-License-Identifier: Apache-2.0
# specula_core_tests: unit tests of the scene model, the built-in plugins, the JSON loader,
# the POV-Ray translator and the native renderer. Included from tests/CMakeLists.txt, so
# CMAKE_CURRENT_SOURCE_DIR is tests/ and SPECULA_TEST_DIR locates the golden files.
include(GoogleTest)
# Every test file of these folders: adding a test is adding its file.
file(GLOB SPECULA_CORE_TEST_FILES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_LIST_DIR}/materials/*_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sceneio/*_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/translator/*_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/renderer/*_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/importer/*_test.cpp)
list(SORT SPECULA_CORE_TEST_FILES)
add_executable(specula_core_tests ${SPECULA_CORE_TEST_FILES})
target_link_libraries(specula_core_tests PRIVATE
  specula_test_main
  specula_materials
  specula_sceneio
  specula_translator
  specula_renderer
  specula_importer
  specula_validation
  specula_warnings
  nlohmann_json::nlohmann_json
)
target_compile_definitions(specula_core_tests PRIVATE SPECULA_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# tests/ itself, for the shared helpers in tests/support/.
target_include_directories(specula_core_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR})
gtest_discover_tests(specula_core_tests DISCOVERY_TIMEOUT 30)
