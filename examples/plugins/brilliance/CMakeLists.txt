# SPDX-License-Identifier: Apache-2.0
# An external plugin, built as one outside this tree is (docs/plugins-external.md): in
# Specula's build it becomes build/plugins/libspecula_brilliance.so; on its own it finds an
# installed Specula:  cmake -S examples/plugins/brilliance -B b -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(specula_brilliance LANGUAGES CXX)
if(NOT COMMAND specula_add_plugin)
  find_package(Specula REQUIRED)
endif()
specula_add_plugin(specula_brilliance
  SOURCES brilliant_diffuse.cpp
  TEMPLATE brilliant_diffuse.pov
  TEMPLATE_FUNCTION brilliance_templates
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
if(TARGET specula_warnings)  # Specula's own build: its warnings as errors
  target_link_libraries(specula_brilliance PRIVATE specula_warnings)
endif()
# A program that loads the plugin from $SPECULA_PLUGIN_PATH and uses it.
add_executable(use_brilliance use_plugin.cpp)
target_compile_features(use_brilliance PRIVATE cxx_std_20)
target_link_libraries(use_brilliance PRIVATE Specula::specula)
