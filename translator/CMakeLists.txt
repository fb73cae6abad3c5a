# SPDX-License-Identifier: Apache-2.0
# Scene -> POV-Ray SDL. The templates in povray_templates/ are embedded at build time.
file(GLOB_RECURSE SPECULA_POV_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/povray_templates/*.pov)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/embedded_templates.cpp)
specula_embed_files(${embedded} embedded_povray_templates ${PROJECT_SOURCE_DIR}/povray_templates
  ${SPECULA_POV_TEMPLATES})

# A plugin's POV-Ray side that derives values (povray_templates/<kind>s/<name>.cpp) registers
# itself: every such file is compiled in, found by glob.
file(GLOB SPECULA_POV_DERIVES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/povray_templates/*/*.cpp)
list(SORT SPECULA_POV_DERIVES)

add_library(specula_translator SHARED
  builtin_impls.cpp
  conventions.cpp
  declarations.cpp
  environment_sdl.cpp
  facets_sdl.cpp
  light_sdl.cpp
  mesh_sdl.cpp
  pov_impl.cpp
  povray_writer.cpp
  procedural_sdl.cpp
  sdl.cpp
  templates.cpp
  texture_sdl.cpp
  ${embedded}
  ${SPECULA_POV_DERIVES}
)
add_library(Specula::translator ALIAS specula_translator)
target_compile_definitions(specula_translator PRIVATE SPECULA_VERSION="${PROJECT_VERSION}")
target_link_libraries(specula_translator PUBLIC specula_materials PRIVATE specula_warnings)
