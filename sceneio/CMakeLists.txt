# SPDX-License-Identifier: Apache-2.0
# JSON scene files -> Scene.
add_library(specula_sceneio SHARED json_document.cpp scene_json.cpp scene_libraries.cpp
  scene_patterns.cpp
  scene_overrides.cpp)
add_library(Specula::sceneio ALIAS specula_sceneio)
target_link_libraries(specula_sceneio PUBLIC specula_materials nlohmann_json::nlohmann_json PRIVATE specula_warnings)
