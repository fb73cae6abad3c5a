# SPDX-License-Identifier: Apache-2.0
# The native renderer: Embree intersection, TBB tiles.
add_library(specula_renderer SHARED environment.cpp geometry.cpp mesh_shading.cpp plan.cpp
  image_memory.cpp offsets.cpp rebase.cpp render.cpp scanline.cpp)
add_library(Specula::renderer ALIAS specula_renderer)
target_link_libraries(specula_renderer PUBLIC specula_materials PRIVATE embree TBB::tbb specula_warnings)
