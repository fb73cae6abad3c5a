# SPDX-License-Identifier: Apache-2.0
# The `specula` command line (build/bin/specula).
add_executable(specula main.cpp cmd_render.cpp cmd_export.cpp cmd_validate.cpp cmd_plugins.cpp)
target_compile_definitions(specula PRIVATE
  SPECULA_VERSION_STRING="specula ${PROJECT_VERSION}"
  SPECULA_DEFAULT_SUITE="${PROJECT_SOURCE_DIR}/validation/suite")
target_link_libraries(specula PRIVATE specula_validate CLI11::CLI11 specula_warnings)
