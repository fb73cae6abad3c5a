# SPDX-License-Identifier: Apache-2.0
# POV-Ray's scene language -> Specula's scenes and material libraries.
add_library(specula_importer SHARED pov_lexer.cpp pov_parser.cpp pov_expr.cpp pov_blocks.cpp
  pov_to_specula.cpp pov_scene_blocks.cpp pov_scene_to_specula.cpp
  pov_image_blocks.cpp pov_mesh_block.cpp pov_texture_blocks.cpp pov_pigment_blocks.cpp)
add_library(Specula::importer ALIAS specula_importer)
target_link_libraries(specula_importer PUBLIC specula_materials specula_translator
                      nlohmann_json::nlohmann_json
                      PRIVATE specula_warnings)
# POV-Ray's own include folder (Debian's povray-includes), searched last by `specula import`.
find_path(SPECULA_POVRAY_INCLUDE_DIR colors.inc PATHS /usr/share/povray-3.7/include
  /usr/share/povray/include NO_DEFAULT_PATH)
if(NOT SPECULA_POVRAY_INCLUDE_DIR)
  set(SPECULA_POVRAY_INCLUDE_DIR "")
endif()
target_compile_definitions(specula_importer PRIVATE
  SPECULA_POVRAY_INCLUDE_DIR="${SPECULA_POVRAY_INCLUDE_DIR}")
