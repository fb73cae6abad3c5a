# SPDX-License-Identifier: Apache-2.0
# specula_plugin_check: random configurations drawn from a plugin's own schema and the checks
# that hold for every plugin whatever its formula. Installed (Specula::plugin_check) and run by
# `specula check-plugin`, so that an external plugin's author checks it from the package;
# Specula's property tests (tests/precision) build on the same configurations.
add_library(specula_plugin_check SHARED
  cases.cpp
  check.cpp
  generate.cpp
)
add_library(Specula::plugin_check ALIAS specula_plugin_check)
target_include_directories(specula_plugin_check PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_plugin_check
  PUBLIC
    specula_materials
  PRIVATE
    Specula::warnings
)
