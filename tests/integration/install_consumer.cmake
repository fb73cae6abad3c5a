# SPDX-License-Identifier: Apache-2.0
# ctest driver: installs Specula into a scratch prefix, then builds and runs, as separate
# projects that find it with find_package(Specula) and see no source tree but their own: the
# authoring example, the README's C++ example, and the brilliance plugin with a program using it.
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
# The README's C++ example as it is printed there: copied out of README.md, built against the
# installed package, run; it writes an EXR, a PNG (the shipped colour config, found by the
# installed library itself) and a .pov.
file(READ "${SRC}/README.md" readme)
string(FIND "${readme}" "## Using Specula from C++" at)
string(SUBSTRING "${readme}" ${at} -1 readme)
string(FIND "${readme}" "```cpp\n" open)
math(EXPR open "${open} + 7")
string(SUBSTRING "${readme}" ${open} -1 readme)
string(FIND "${readme}" "```" close)
string(SUBSTRING "${readme}" 0 ${close} example)
file(WRITE "${WORK}/readme/main.cpp" "${example}")
file(WRITE "${WORK}/readme/CMakeLists.txt" "cmake_minimum_required(VERSION 3.22)
project(readme_example LANGUAGES CXX)
find_package(Specula REQUIRED)
add_executable(readme_example main.cpp)
target_compile_features(readme_example PRIVATE cxx_std_20)
target_link_libraries(readme_example PRIVATE Specula::specula)
")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${WORK}/readme" -B "${WORK}/readme/build"
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the README example failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/readme/build" RESULT_VARIABLE rc
  OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the README's C++ example does not compile as written (${rc}):\n${log}")
endif()
file(MAKE_DIRECTORY "${WORK}/readme/out")
# No $OCIO: the PNG must come through the shipped config without the program naming it.
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=OCIO "${WORK}/readme/build/readme_example"
  WORKING_DIRECTORY "${WORK}/readme/out" RESULT_VARIABLE rc ERROR_VARIABLE err)
foreach(f scene.exr scene.png scene.pov)
  if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/readme/out/${f}")
    message(FATAL_ERROR "the README's C++ example did not write ${f} (${rc}): ${err}")
  endif()
endforeach()
# An external plugin from the installed package alone: the brilliance example configured
# against the prefix (specula_add_plugin, Specula::materials, Specula::translator, its template
# embedded), then loaded by the installed CLI and by a C++ program through SPECULA_PLUGIN_PATH.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SRC}/examples/plugins/brilliance"
  -B "${WORK}/plugin" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the plugin against the install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/plugin" -j2 RESULT_VARIABLE rc
  OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/plugin/plugins/libspecula_brilliance.so")
  message(FATAL_ERROR "building the plugin from the install failed (${rc}):\n${log}")
endif()
set(plugin_env SPECULA_PLUGIN_PATH=${WORK}/plugin/plugins)
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula" plugins
  RESULT_VARIABLE rc OUTPUT_VARIABLE listing ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT listing MATCHES "term brilliant_diffuse: ")
  message(FATAL_ERROR "the installed specula does not list the plugin (${rc}): ${err}")
endif()
file(WRITE "${WORK}/plugin/scene.json" [=[{"image": {"width": 32, "height": 24},
  "camera": {"location": [0, 0, 4], "look_at": [0, 0, 0], "angle": 40},
  "lights": [{"type": "point", "position": [2, 3, 4]}],
  "materials": {"m": {"color": [0.8, 0.6, 0.2], "ambient": {"ka": 0.1},
                      "brilliant_diffuse": {"kd": 0.7, "brilliance": 3}}},
  "objects": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}]}
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula" export
  "${WORK}/plugin/scene.json" -o "${WORK}/plugin/scene.pov" RESULT_VARIABLE rc ERROR_VARIABLE err)
set(pov "")
if(EXISTS "${WORK}/plugin/scene.pov")
  file(READ "${WORK}/plugin/scene.pov" pov)
endif()
if(NOT rc EQUAL 0 OR NOT pov MATCHES "diffuse 0.7 brilliance 3")
  message(FATAL_ERROR "the installed specula did not export with the plugin's template (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula" render
  "${WORK}/plugin/scene.json" -o "${WORK}/plugin/scene.exr" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed specula did not render with the plugin (${rc}): ${err}")
endif()
file(MAKE_DIRECTORY "${WORK}/plugin/out")
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/plugin/use_brilliance"
  "${WORK}/plugin/out" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(pov "")
if(EXISTS "${WORK}/plugin/out/plugin.pov")
  file(READ "${WORK}/plugin/out/plugin.pov" pov)
endif()
if(NOT rc EQUAL 0 OR NOT EXISTS "${WORK}/plugin/out/plugin.png" OR
   NOT pov MATCHES "diffuse 0.7 brilliance 3")
  message(FATAL_ERROR "the C++ program did not use the plugin (${rc}): ${out} ${err}")
endif()
# The plugin's validation route: a suite of the plugin's own, one case with its term, run by
# the installed `specula validate` against POV-Ray through the plugin's template.
file(MAKE_DIRECTORY "${WORK}/plugin/suite/brilliance")
file(COPY_FILE "${WORK}/plugin/scene.json" "${WORK}/plugin/suite/brilliance/scene.json")
file(WRITE "${WORK}/plugin/suite/brilliance/case.json" [=[{"description": "The plugin's term.",
  "scene": "scene.json", "spp": 1,
  "reference": {"file": "reference.exr", "colorspace": "lin_rec709"},
  "thresholds": {"native_vs_povray": {"max_mean_abs": 0.001, "max_frac_over_1_255": 0.001,
                                      "reason": "the suite's 1/1000 gate"},
                 "native_vs_reference": {"max_mean_abs": 1e-05, "max_frac_over_1_255": 0,
                                         "reason": "an earlier native render"}}}
]=])
# The first run writes the case's reference from the native render, the second judges.
foreach(pass IN ITEMS --update-references "")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula"
    validate --suite "${WORK}/plugin/suite" --out "${WORK}/plugin/validation" ${pass}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "1/1 cases pass")
    message(FATAL_ERROR "the plugin's own suite did not validate (${rc}): ${out} ${err}")
  endif()
endforeach()
# The plugin's property checks from the installed package alone: random configurations of its
# own schema through the installed `specula check-plugin`.
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula"
  check-plugin brilliant_diffuse --count 5000 RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "term brilliant_diffuse: 5000 configurations \\(seed [0-9]+\\), every property holds")
  message(FATAL_ERROR "check-plugin did not pass the example plugin (${rc}): ${out} ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env ${plugin_env} "${WORK}/prefix/bin/specula"
  check-plugin brilliant_difuse RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no term, light or effect plugin 'brilliant_difuse' \\(did you mean 'brilliant_diffuse'\\?\\)")
  message(FATAL_ERROR "check-plugin on a misspelt name: exit ${rc}: ${out} ${err}")
endif()
# And they can fail: a plugin whose direct light goes negative, built from the install too,
# named with the property and the seed that reproduces it.
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SRC}/tests/integration/broken_plugin"
  -B "${WORK}/broken" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${WORK}/prefix
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the broken plugin against the install failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}/broken" RESULT_VARIABLE rc
  OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the broken plugin from the install failed (${rc}):\n${log}")
endif()
execute_process(COMMAND "${WORK}/prefix/bin/specula" check-plugin offset_lambert
  --plugin-path "${WORK}/broken/plugins" --count 2000 RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "term offset_lambert: property \"non-negative\" fails for seed [0-9]+: direct: float \\[-" OR
   NOT out MATCHES "reproduce: specula check-plugin offset_lambert --only [0-9]+")
  message(FATAL_ERROR "check-plugin did not report the broken plugin (${rc}): ${out} ${err}")
endif()
string(REGEX MATCH "fails for seed ([0-9]+)" seed "${out}")
set(seed ${CMAKE_MATCH_1})
execute_process(COMMAND "${WORK}/prefix/bin/specula" check-plugin offset_lambert
  --plugin-path "${WORK}/broken/plugins" --only ${seed} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 1 OR NOT out MATCHES "1 of 1 configurations fail")
  message(FATAL_ERROR "check-plugin --only ${seed} did not reproduce the failure (${rc}): ${out}")
endif()
