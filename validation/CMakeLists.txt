# SPDX-License-Identifier: Apache-2.0
# specula_validation: POV-Ray runner, metrics and reports. Image I/O and OCIO colour
# management come from specula_imaging.
# report.css and report.js are inlined into report.html: read them into a generated source,
# and re-configure when they change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/report.css ${CMAKE_CURRENT_SOURCE_DIR}/report.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.css SPECULA_REPORT_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.js SPECULA_REPORT_JS)
configure_file(report_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp @ONLY)

add_library(specula_validation SHARED
  ciede2000.cpp
  diff_images.cpp
  junit.cpp
  metrics.cpp
  povray_runner.cpp
  process.cpp
  report.cpp
  report_compare.cpp
  report_html.cpp
  report_merge.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  shard.cpp
  study.cpp
  viewer_data.cpp
)
add_library(Specula::validation ALIAS specula_validation)
target_include_directories(specula_validation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_validation
  PUBLIC
    specula_materials
    specula_imaging
    nlohmann_json::nlohmann_json
  PRIVATE
    Specula::warnings
)

# The suite runner: ties scene loading, both renderers, comparison and the report together.
add_library(specula_validate STATIC suite.cpp study_run.cpp pov_bakes.cpp bench_spec.cpp
  bench_run.cpp bench_report.cpp bench_html.cpp)
add_library(Specula::validate ALIAS specula_validate)
target_compile_definitions(specula_validate PRIVATE SPECULA_VERSION="${PROJECT_VERSION}")
target_link_libraries(specula_validate PUBLIC specula_validation specula_renderer specula_sceneio
  specula_translator PRIVATE specula_warnings)
