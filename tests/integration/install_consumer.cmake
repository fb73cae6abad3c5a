# SPDX-License-Identifier: Apache-2.0
# ctest driver: installs Specula into a scratch prefix, then builds and runs the authoring
# example as a separate project that finds it with find_package(Specula).
# -DBUILD=<build dir> -DSRC=<source dir> -DWORK=<scratch dir>
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${WORK}/prefix"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SRC}/examples/author_scene" -B "${WORK}/build"
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/build" -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed (${rc})")
endif()
file(MAKE_DIRECTORY "${WORK}/out")
execute_process(COMMAND "${WORK}/build/author_scene" "${WORK}/out" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/out/scene.exr")
  message(FATAL_ERROR "the installed consumer did not run (${rc})")
endif()
execute_process(COMMAND "${WORK}/prefix/bin/specula" validate --case ambient_only --out "${WORK}/val"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed specula validate failed (${rc})")
endif()
# A PNG needs the imaging module (OIIO, OCIO), which the installed libspecula_imaging loads from
# the specula/ folder beside itself: this fails if the install left it out or put it elsewhere.
execute_process(COMMAND "${WORK}/prefix/bin/specula" render
  "${WORK}/prefix/share/specula/suite/ambient_only/scene.json" -o "${WORK}/out/ambient.png"
  RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/out/ambient.png")
  message(FATAL_ERROR "the installed specula could not write a PNG (${rc}): ${err}")
endif()
