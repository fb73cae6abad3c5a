# SPDX-License-Identifier: Apache-2.0
# specula_imaging_tests: image files, colour management, the texture cache and its filters.
# Links only specula_imaging (and OIIO to write test images), which keeps the layer free of
# validation and the renderer.
include(GoogleTest)
add_executable(specula_imaging_tests
  color_test.cpp
  image_io_test.cpp
  input_file_test.cpp
  interrupt_test.cpp
  mip_pyramid_test.cpp
  suggest_test.cpp
  summed_area_test.cpp
  texture_cache_test.cpp
  texture_filters_test.cpp
  texture_memory_test.cpp
  texture_sample_test.cpp
)
target_include_directories(specula_imaging_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(specula_imaging_tests PRIVATE
  Specula::imaging
  OpenImageIO::OpenImageIO
  Imath::Imath
  specula_test_main
  Specula::warnings
)
# The prefix names the layer, so `ctest -R imaging` runs all of it.
gtest_discover_tests(specula_imaging_tests TEST_PREFIX "imaging." DISCOVERY_TIMEOUT 30)

# The cross-check against OIIO's own TextureSystem, apart: in an AddressSanitizer tree it runs
# with new_delete_type_mismatch=0, because OIIO 2.4's TextureSystem::destroy deletes its
# 184-byte implementation through a base of size 1 (inside libOpenImageIO; ASan cannot
# suppress one library's finding by stack). Every other test keeps the check.
add_executable(specula_imaging_oiio_tests oiio_texture_crosscheck_test.cpp)
target_include_directories(specula_imaging_oiio_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(specula_imaging_oiio_tests PRIVATE Specula::imaging OpenImageIO::OpenImageIO
  Imath::Imath specula_test_main Specula::warnings)
set(oiio_test_env "")
if("address" IN_LIST SPECULA_SANITIZE)
  set(oiio_test_env ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:new_delete_type_mismatch=0")
endif()
gtest_discover_tests(specula_imaging_oiio_tests TEST_PREFIX "imaging." DISCOVERY_TIMEOUT 30
  PROPERTIES ${oiio_test_env})
