# SPDX-License-Identifier: Apache-2.0
include(GoogleTest)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/validation/CMakeLists.txt)
  add_subdirectory(validation)
endif()
