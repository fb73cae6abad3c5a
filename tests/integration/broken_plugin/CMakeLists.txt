# SPDX-License-Identifier: Apache-2.0
# A deliberately wrong external plugin, built from an installed Specula by the install test
# (install_consumer.cmake) so that `specula check-plugin` is seen to fail on it.
cmake_minimum_required(VERSION 3.22)
project(specula_broken_plugin LANGUAGES CXX)
find_package(Specula REQUIRED)
specula_add_plugin(specula_offset_lambert SOURCES offset_lambert.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
