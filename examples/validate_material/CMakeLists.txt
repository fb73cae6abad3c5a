# SPDX-License-Identifier: Apache-2.0
# A program validating one material against POV-Ray. Inside the Specula tree it is added with
# add_subdirectory; on its own it finds an installed Specula:
#   cmake -S examples/validate_material -B b -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(specula_validate_material LANGUAGES CXX)
if(NOT TARGET Specula::specula)
  find_package(Specula REQUIRED)
endif()
add_executable(validate_material main.cpp)
target_compile_features(validate_material PRIVATE cxx_std_20)
target_link_libraries(validate_material PRIVATE Specula::specula)
