# SPDX-License-Identifier: Apache-2.0
# specula_imaging_tests: image files, colour management, the texture cache and its filters.
# Links only specula_imaging (and OIIO to write test images), which keeps the layer free of
# validation and the renderer.
include(GoogleTest)
add_executable(specula_imaging_tests
  color_test.cpp
  image_io_test.cpp
  interrupt_test.cpp
  mip_pyramid_test.cpp
  oiio_texture_crosscheck_test.cpp
  summed_area_test.cpp
  texture_cache_test.cpp
  texture_filters_test.cpp
  texture_sample_test.cpp
)
# temp_dir.h is shared with the validation tests.
target_include_directories(specula_imaging_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../validation
  ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(specula_imaging_tests PRIVATE
  Specula::imaging
  OpenImageIO::OpenImageIO
  Imath::Imath
  GTest::gtest_main
  Specula::warnings
)
# The prefix names the layer, so `ctest -R imaging` runs all of it.
gtest_discover_tests(specula_imaging_tests TEST_PREFIX "imaging." DISCOVERY_TIMEOUT 30)
