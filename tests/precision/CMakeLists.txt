# SPDX-License-Identifier: Apache-2.0
# specula_precision_tests: the property tests over every plugin's schema, float against the
# double-precision reference, and the geometric robustness of hits and shadow rays
# (docs/precision.md). Its own executable, so CI can time it and `ctest -L precision` runs it.
# Each plugin's model is a file of its own (models/<kind>s/), so a new plugin adds one here.
file(GLOB SPECULA_PLUGIN_MODELS CONFIGURE_DEPENDS models/*/*.cpp)
add_executable(specula_precision_tests
  ${SPECULA_PLUGIN_MODELS}
  external_plugins.cpp
  models.cpp
  models/shared.cpp
  property_test.cpp
  geometry_test.cpp
  reference_render_test.cpp
)
target_link_libraries(specula_precision_tests PRIVATE
  specula_test_main
  specula_plugin_check
  specula_materials
  specula_renderer
  specula_sceneio
  specula_warnings
)
target_include_directories(specula_precision_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The property tests also cover the external example plugin, loaded from its library.
target_compile_definitions(specula_precision_tests PRIVATE
  SPECULA_PLUGIN_DIR="${CMAKE_BINARY_DIR}/plugins")
add_dependencies(specula_precision_tests specula_brilliance)
gtest_discover_tests(specula_precision_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS precision)
