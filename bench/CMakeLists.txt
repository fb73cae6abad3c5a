# SPDX-License-Identifier: Apache-2.0
# specula_bench links no image library, so it also runs under valgrind (callgrind counts
# instructions where the VM's timings are noisy). The texture filters need the texture cache
# and therefore OIIO: their benchmark is its own program.
add_executable(specula_bench render_bench.cpp fresnel_bench.cpp noise_bench.cpp mesh_bench.cpp
  summed_area_bench.cpp)
target_link_libraries(specula_bench PRIVATE benchmark::benchmark specula_renderer specula_warnings)

add_executable(specula_texture_bench texture_bench.cpp)
# It renders the suite's aliasing case from the source tree.
target_compile_definitions(specula_texture_bench PRIVATE
  SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SPECULA_OCIO_CONFIG="${PROJECT_SOURCE_DIR}/imaging/config.ocio")
target_link_libraries(specula_texture_bench PRIVATE benchmark::benchmark
  specula_renderer specula_sceneio specula_imaging nlohmann_json::nlohmann_json specula_warnings)
