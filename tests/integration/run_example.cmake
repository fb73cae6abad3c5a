# SPDX-License-Identifier: Apache-2.0
# ctest driver: runs the C++ authoring example and checks what it wrote.
# -DEXE=<author_scene> -DOUT=<dir>
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND "${EXE}" "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "author_scene exited with ${rc}")
endif()
foreach(f scene.exr scene.pov)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "author_scene did not write ${f}")
  endif()
endforeach()
file(READ "${OUT}/scene.pov" pov)
if(NOT pov MATCHES "#version 3.7;" OR NOT pov MATCHES "phong 0.6 phong_size 60")
  message(FATAL_ERROR "scene.pov lacks the expected SDL")
endif()
