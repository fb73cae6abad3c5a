# SPDX-License-Identifier: Apache-2.0
# specula_imaging: image files (OIIO), colour management (OCIO and the shipped config.ocio) and
# the texture cache with its filters (mip pyramid, summed-area table). Below both the renderer
# and validation, depending on neither.
add_library(specula_imaging SHARED
  atomic_file.cpp
  color.cpp
  image_io.cpp
  mip_pyramid.cpp
  summed_area.cpp
  texture_cache.cpp
)
add_library(Specula::imaging ALIAS specula_imaging)
target_include_directories(specula_imaging PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
# materials only for Image and InputError; the image libraries stay out of public headers.
target_link_libraries(specula_imaging
  PUBLIC
    specula_materials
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
