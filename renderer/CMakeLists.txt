# SPDX-License-Identifier: Apache-2.0
# The native renderer: Embree intersection, TBB tiles.
add_library(specula_renderer SHARED
  adaptive.cpp
  bump_mapping.cpp
  compile.cpp
  environment.cpp
  geometry.cpp
  geometry_crossings.cpp
  geometry_proofs.cpp
  image_memory.cpp
  light_loop.cpp
  light_split.cpp
  mesh_shading.cpp
  offsets.cpp
  pattern_inputs.cpp
  plan.cpp
  rebase.cpp
  render.cpp
  tile_loops.cpp
  scanline.cpp
  secondary_rays.cpp
  tiles.cpp
  layered.cpp
  tracer.cpp
  visibility_baseline.cpp
)
add_library(Specula::renderer ALIAS specula_renderer)
target_link_libraries(specula_renderer PUBLIC specula_materials PRIVATE embree TBB::tbb specula_warnings)
# Under ThreadSanitizer the tile loop is compiled as libtbb is, uninstrumented, and tells TSan
# the hand-overs TBB makes (renderer/tiles.cpp says why).
if("thread" IN_LIST SPECULA_SANITIZE)
  set_source_files_properties(tiles.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=thread
    COMPILE_DEFINITIONS SPECULA_TSAN_HANDOVERS)
endif()
