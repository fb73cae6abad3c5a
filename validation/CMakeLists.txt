# SPDX-License-Identifier: Apache-2.0
# specula_validation: POV-Ray runner, image I/O, OCIO colour management, metrics and reports.
add_library(specula_validation SHARED
  atomic_file.cpp
  ciede2000.cpp
  color.cpp
  image_io.cpp
  metrics.cpp
  povray_runner.cpp
  process.cpp
  report.cpp
  report_html.cpp
)
add_library(Specula::validation ALIAS specula_validation)
target_include_directories(specula_validation PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_validation
  PUBLIC
    specula_materials
    nlohmann_json::nlohmann_json
  PRIVATE
    OpenImageIO::OpenImageIO
    OpenColorIO::OpenColorIO
    OpenEXR::OpenEXR
    Imath::Imath
    Specula::warnings
)
# The shipped config, for callers that have no $OCIO (ColorManager::from_environment).
target_compile_definitions(specula_validation
  PUBLIC $<BUILD_INTERFACE:SPECULA_DEFAULT_OCIO_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config.ocio">)

# The suite runner: ties scene loading, both renderers, comparison and the report together.
add_library(specula_validate STATIC suite.cpp)
add_library(Specula::validate ALIAS specula_validate)
target_compile_definitions(specula_validate PRIVATE SPECULA_VERSION="${PROJECT_VERSION}")
target_link_libraries(specula_validate PUBLIC specula_validation specula_renderer specula_sceneio
  specula_translator PRIVATE specula_warnings)
