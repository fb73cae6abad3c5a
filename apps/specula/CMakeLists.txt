# SPDX-License-Identifier: Apache-2.0
# The `specula` command line (build/bin/specula).
add_executable(specula_cli main.cpp cmd_render.cpp cmd_export.cpp cmd_import.cpp cmd_validate.cpp
  cmd_report.cpp cmd_plugins.cpp cmd_bench.cpp cmd_check_plugin.cpp usage.cpp)

target_compile_definitions(specula_cli PRIVATE
  SPECULA_VERSION_STRING="specula ${PROJECT_VERSION}"
  SPECULA_DEFAULT_SUITE="${PROJECT_SOURCE_DIR}/validation/suite"
  SPECULA_DEFAULT_BENCH_SUITE="${PROJECT_SOURCE_DIR}/bench/scenes")
target_link_libraries(specula_cli PRIVATE specula_validate specula_benchmark specula_importer
  specula_sceneio specula_plugin_check CLI11::CLI11
  specula_warnings)
set_target_properties(specula_cli PROPERTIES OUTPUT_NAME specula)
