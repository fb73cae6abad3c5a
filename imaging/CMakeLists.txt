# SPDX-License-Identifier: Apache-2.0
# specula_imaging: image files (OIIO), colour management (OCIO and the shipped config.ocio) and
# the texture cache with its filters (mip pyramid, summed-area table). Below both the renderer
# and validation, depending on neither.
# specula_texels: textures in memory and their filters (mip pyramid, summed-area table, the
# lookups), with no image library, so that the materials library's image pattern can sample
# them without pulling OIIO and OCIO into every program that links it.
add_library(specula_texels SHARED
  mip_pyramid.cpp
  summed_area.cpp
  texture_sample.cpp
)
add_library(Specula::texels ALIAS specula_texels)
target_include_directories(specula_texels PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_texels PRIVATE Specula::warnings)

add_library(specula_imaging SHARED
  atomic_file.cpp
  interrupt.cpp
  color.cpp
  image_io.cpp
  texture_cache.cpp
)
add_library(Specula::imaging ALIAS specula_imaging)
target_include_directories(specula_imaging PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
# materials only for Image and InputError; the image libraries stay out of public headers.
target_link_libraries(specula_imaging
  PUBLIC
    specula_materials
    specula_texels
  PRIVATE
    OpenImageIO::OpenImageIO
    OpenColorIO::OpenColorIO
    OpenEXR::OpenEXR
    Imath::Imath
    Specula::warnings
)
# The shipped config, for callers that have no $OCIO (ColorManager::from_environment).
target_compile_definitions(specula_imaging
  PUBLIC $<BUILD_INTERFACE:SPECULA_DEFAULT_OCIO_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config.ocio">)
