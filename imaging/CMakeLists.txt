# SPDX-License-Identifier: Apache-2.0
# The ground floor of the project: nothing here includes materials/, the renderer or validation.
# specula_texels: images and textures in memory (Image and its pixel allocator, the error types
# every layer throws) and the texture filters (mip pyramid, summed-area table, the lookups),
# with no image library, so that the materials library's image pattern can sample them
# without pulling OIIO and OCIO into every program that links it.
add_library(specula_texels SHARED
  input_file.cpp
  memory_budget.cpp
  mip_pyramid.cpp
  pixel_allocator.cpp
  summed_area.cpp
  texture_memory.cpp
  texture_sample.cpp
)
add_library(Specula::texels ALIAS specula_texels)
target_include_directories(specula_texels PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
target_link_libraries(specula_texels PUBLIC glm::glm PRIVATE Specula::warnings)

# specula_imaging: the image and colour API (image_io.h, color.h, texture_cache.h), above
# specula_texels and below the materials library. It links
# OpenEXR for the linear EXR output, and no OpenImageIO or OpenColorIO: those live in the
# imaging module below, which it loads with dlopen on the first image read, non-EXR write or
# colour transform (module_api.h), so that commands that need none start in milliseconds.
add_library(specula_imaging SHARED
  atomic_file.cpp
  interrupt.cpp
  color.cpp
  image_io.cpp
  image_out.cpp
  module_loader.cpp
  texture_cache.cpp
)
add_library(Specula::imaging ALIAS specula_imaging)
target_include_directories(specula_imaging PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/specula>)
# The image libraries stay out of public headers.
target_link_libraries(specula_imaging
  PUBLIC
    specula_texels
  PRIVATE
    OpenEXR::OpenEXR
    Imath::Imath
    ${CMAKE_DL_LIBS}
    Specula::warnings
)
# The shipped config, for callers that have no $OCIO (ColorManager::from_environment).
target_compile_definitions(specula_imaging
  PUBLIC $<BUILD_INTERFACE:SPECULA_DEFAULT_OCIO_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config.ocio">
  PRIVATE SPECULA_IMAGING_MODULE_FILE="$<TARGET_FILE_NAME:specula_imaging_oiio>"
    SPECULA_SOURCE_OCIO_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config.ocio")

# The imaging module: OpenImageIO and OpenColorIO behind module_api.h, in lib/specula/ beside
# libspecula_imaging.so (build tree and installed prefix alike), where the loader looks for it.
add_library(specula_imaging_oiio MODULE
  module/oiio_module.cpp
  module/ocio_config.cpp
  module/stderr_capture.cpp
)
target_include_directories(specula_imaging_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula_imaging_oiio
  PRIVATE
    specula_texels
    OpenImageIO::OpenImageIO
    OpenColorIO::OpenColorIO
    Specula::warnings
)
set_target_properties(specula_imaging_oiio PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/specula
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# Whatever links specula_imaging can load the module: build it too.
add_dependencies(specula_imaging specula_imaging_oiio)
