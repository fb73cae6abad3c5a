# SPDX-License-Identifier: Apache-2.0
# An external plugin as a loadable module: build/plugins/libspecula_brilliance.so.
specula_embed_files(${CMAKE_CURRENT_BINARY_DIR}/brilliance_templates.cpp brilliance_templates
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/brilliant_diffuse.pov)
add_library(specula_brilliance MODULE brilliant_diffuse.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/brilliance_templates.cpp)
target_link_libraries(specula_brilliance PRIVATE specula_materials specula_translator specula_warnings)
set_target_properties(specula_brilliance PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
  CXX_VISIBILITY_PRESET hidden)
