# SPDX-License-Identifier: Apache-2.0
add_executable(specula_bench render_bench.cpp fresnel_bench.cpp noise_bench.cpp texture_bench.cpp)
# The texture benchmark renders the suite's aliasing case from the source tree.
target_compile_definitions(specula_bench PRIVATE SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(specula_bench PRIVATE benchmark::benchmark specula_renderer specula_sceneio
  nlohmann_json::nlohmann_json specula_warnings)
