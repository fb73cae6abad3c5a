# SPDX-License-Identifier: Apache-2.0
# specula_validation: POV-Ray runner, metrics, difference images, shards and studies, the parts
# that report/ and benchmark/ build on. Image I/O and OCIO colour management come from
# specula_imaging.
add_library(specula_validation SHARED
  ciede2000.cpp
  diff_images.cpp
  metrics.cpp
  pov_bakes.cpp
  pov_noise_table.cpp
  povray_runner.cpp
  process.cpp
  shard.cpp
  study.cpp
)
add_library(Specula::validation ALIAS specula_validation)
target_include_directories(specula_validation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_validation
  PUBLIC
    specula_materials
    specula_imaging
    specula_translator
    nlohmann_json::nlohmann_json
  PRIVATE
    Specula::warnings
)

# The suite runner: ties scene loading, both renderers, comparison and the report together.
add_library(specula_validate STATIC suite.cpp study_run.cpp thresholds.cpp library_suite.cpp
  pov_default_maps.cpp)
add_library(Specula::validate ALIAS specula_validate)
target_compile_definitions(specula_validate PRIVATE SPECULA_VERSION="${PROJECT_VERSION}")
target_link_libraries(specula_validate PUBLIC specula_validation specula_report specula_renderer
  specula_sceneio specula_translator specula_importer PRIVATE specula_warnings)
