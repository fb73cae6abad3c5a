# SPDX-License-Identifier: Apache-2.0
# specula_validation_tests: unit tests of the validation components (POV-Ray tests skip
# themselves when povray is not installed).
include(GoogleTest)
add_executable(specula_validation_tests
  case_spec_test.cpp
  ciede2000_test.cpp
  metrics_test.cpp
  pov_default_maps_test.cpp
  pov_noise_test.cpp
  pov_patterns_test.cpp
  povray_runner_test.cpp
  statistics_test.cpp
  thresholds_test.cpp
)
target_link_libraries(specula_validation_tests PRIVATE
  Specula::validation
  Specula::validate
  OpenImageIO::OpenImageIO
  Imath::Imath
  specula_test_main
  Specula::warnings
)
target_include_directories(specula_validation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(specula_validation_tests PRIVATE
  SPECULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(specula_validation_tests DISCOVERY_TIMEOUT 30)
