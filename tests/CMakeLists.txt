# SPDX-License-Identifier: Apache-2.0
include(GoogleTest)

# Every test program's main(): GoogleTest's, with TBB's workers joined before exit.
add_library(specula_test_main STATIC support/test_main.cpp)
target_include_directories(specula_test_main PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(specula_test_main PUBLIC GTest::gtest PRIVATE specula_renderer specula_warnings)

add_subdirectory(imaging)
add_subdirectory(validation)
add_subdirectory(report)
add_subdirectory(benchmark)
include(${CMAKE_CURRENT_SOURCE_DIR}/core_tests.cmake)
add_subdirectory(cli)
add_subdirectory(integration)
add_subdirectory(precision)
add_subdirectory(sanitizers)

# One house style (.clang-format), checked like any other test.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE SPECULA_FORMATTED CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/materials/*.h ${PROJECT_SOURCE_DIR}/materials/*.cpp
    ${PROJECT_SOURCE_DIR}/renderer/*.h ${PROJECT_SOURCE_DIR}/renderer/*.cpp
    ${PROJECT_SOURCE_DIR}/sceneio/*.h ${PROJECT_SOURCE_DIR}/sceneio/*.cpp
    ${PROJECT_SOURCE_DIR}/importer/*.h ${PROJECT_SOURCE_DIR}/importer/*.cpp
    ${PROJECT_SOURCE_DIR}/translator/*.h ${PROJECT_SOURCE_DIR}/translator/*.cpp
    ${PROJECT_SOURCE_DIR}/imaging/*.h ${PROJECT_SOURCE_DIR}/imaging/*.cpp
    ${PROJECT_SOURCE_DIR}/validation/*.h ${PROJECT_SOURCE_DIR}/validation/*.cpp
    ${PROJECT_SOURCE_DIR}/report/*.h ${PROJECT_SOURCE_DIR}/report/*.cpp
    ${PROJECT_SOURCE_DIR}/benchmark/*.h ${PROJECT_SOURCE_DIR}/benchmark/*.cpp
    ${PROJECT_SOURCE_DIR}/apps/*.h ${PROJECT_SOURCE_DIR}/apps/*.cpp
    ${PROJECT_SOURCE_DIR}/examples/*.cpp ${PROJECT_SOURCE_DIR}/bench/*.cpp
    ${PROJECT_SOURCE_DIR}/include/*.h ${PROJECT_SOURCE_DIR}/povray_templates/*.cpp
    ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cpp)
  add_test(NAME clang_format COMMAND ${CLANG_FORMAT} --dry-run --Werror ${SPECULA_FORMATTED})
endif()
