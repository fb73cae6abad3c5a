# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.22)
project(Specula VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SPECULA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPECULA_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Every dependency is a Debian package; see dev.sh for the list.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3.13 REQUIRED)
# Debian's ImathTargets.cmake lists the Python bindings, packaged apart (python3-imath), and
# says so in a message CMake cannot silence; Specula uses no Python. Say so before it does
# (OpenImageIO's config is the first to load Imath).
file(GLOB specula_pyimath_listed /usr/lib/*/cmake/Imath/ImathTargets-*.cmake)
file(GLOB specula_pyimath_present /usr/lib/*/libPyImath_Python3*)
if(specula_pyimath_listed AND NOT specula_pyimath_present)
  list(GET specula_pyimath_listed 0 specula_pyimath_file)
  file(STRINGS "${specula_pyimath_file}" specula_pyimath_lines REGEX "PyImath")
  if(specula_pyimath_lines)
    message(STATUS "Imath: the note below that Imath::PyImath_Python3_* references a missing file "
      "is Debian's packaging (its Python bindings are in python3-imath); Specula does not use "
      "them, nothing is wrong")
  endif()
endif()
find_package(OpenImageIO 2.4 REQUIRED)
# Debian puts OpenColorIOConfig.cmake straight into /usr/share/cmake, where CMake's
# package search does not look; point it there unless the user chose another copy.
if(NOT OpenColorIO_DIR AND EXISTS /usr/share/cmake/OpenColorIOConfig.cmake)
  set(OpenColorIO_DIR /usr/share/cmake CACHE PATH "Directory of OpenColorIOConfig.cmake" FORCE)
endif()
find_package(OpenColorIO 2.1 REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(Imath REQUIRED)
# Debian's OpenImageIO target lists /usr/include/opencv4 even without OpenCV, and the
# OpenColorIO config, installed one level too shallow, computes "/include". Drop include
# directories that do not exist rather than install unrelated packages.
function(specula_drop_missing_includes target)
  get_target_property(dirs ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(kept "")
  foreach(d IN LISTS dirs)
    if(EXISTS "${d}")
      list(APPEND kept "${d}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kept}")
endfunction()
specula_drop_missing_includes(OpenImageIO::OpenImageIO)
specula_drop_missing_includes(OpenColorIO::OpenColorIO)

include(cmake/SpeculaSanitize.cmake)
include(cmake/SpeculaWarnings.cmake)
include(cmake/SpeculaEmbed.cmake)
include(cmake/SpeculaPlugin.cmake)

add_subdirectory(materials)
add_subdirectory(sceneio)
add_subdirectory(importer)
add_subdirectory(imaging)
add_subdirectory(renderer)
add_subdirectory(plugincheck)
add_subdirectory(translator)
add_subdirectory(validation)
add_subdirectory(report)
add_subdirectory(benchmark)
add_subdirectory(apps/specula)

# Specula::specula: everything a user program links (include <specula/specula.h>).
add_library(specula INTERFACE)
add_library(Specula::specula ALIAS specula)
target_include_directories(specula INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(specula INTERFACE specula_materials specula_sceneio specula_imaging
  specula_renderer specula_translator specula_validation specula_report)

add_subdirectory(examples)

if(SPECULA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# After enable_testing(): a directory added before it registers no ctest tests, and the fuzz
# tests went unrun that way (the targets built, ctest never listed them).
if(SPECULA_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(SPECULA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

include(cmake/SpeculaInstall.cmake)
