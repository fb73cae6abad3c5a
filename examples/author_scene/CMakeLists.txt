# SPDX-License-Identifier: Apache-2.0
# A user program. Inside the Specula tree it is added with add_subdirectory; on its own it
# finds an installed Specula:  cmake -S examples/author_scene -B b -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.22)
project(specula_author_scene LANGUAGES CXX)
if(NOT TARGET Specula::specula)
  find_package(Specula REQUIRED)
endif()
add_executable(author_scene main.cpp)
target_compile_features(author_scene PRIVATE cxx_std_20)
target_link_libraries(author_scene PRIVATE Specula::specula)
