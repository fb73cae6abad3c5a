# SPDX-License-Identifier: Apache-2.0
# specula_report: a validation run's report as people and machines read it (report.html with
# its viewer, report.json, JUnit XML, pixels.js), read back, compared with a baseline and
# merged from shards. It reports what specula_validation measures.
# report.css and report.js are inlined into report.html: read them into a generated source,
# and re-configure when they change.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/report.css ${CMAKE_CURRENT_SOURCE_DIR}/report.js)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.css SPECULA_REPORT_CSS)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/report.js SPECULA_REPORT_JS)
configure_file(report_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp @ONLY)

# The viewer's pixel data is deflated as the browser's DecompressionStream reads it.
find_package(ZLIB REQUIRED)
add_library(specula_report SHARED
  junit.cpp
  report.cpp
  report_compare.cpp
  report_paths.cpp
  report_html.cpp
  report_merge.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_assets.cpp
  study_html.cpp
  viewer_data.cpp
)
add_library(Specula::report ALIAS specula_report)
target_include_directories(specula_report PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_report
  PUBLIC
    specula_validation
    specula_imaging
    nlohmann_json::nlohmann_json
  PRIVATE
    ZLIB::ZLIB
    Specula::warnings
)
