# SPDX-License-Identifier: Apache-2.0
add_executable(specula_bench render_bench.cpp fresnel_bench.cpp noise_bench.cpp)
target_link_libraries(specula_bench PRIVATE benchmark::benchmark specula_renderer specula_warnings)
