# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (README "Robustness"), built when SPECULA_BUILD_FUZZERS is on (clang; the
# build-asan tree of `./dev.sh test` turns it on with SPECULA_SANITIZE=address;undefined).
# Each ctest test first replays the crashes found so far (regressions/<target>/), then fuzzes
# for SPECULA_FUZZ_SECONDS from a seed corpus made of the bundled suite's files.
set(SPECULA_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz test runs in ctest")

# The code under test carries libFuzzer's coverage counters; the renderer and imaging do not
# (the fuzzers never reach them, and the sanitizer tree's render tests stay fast).
foreach(t specula_sceneio specula_translator specula_validate specula_importer)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

# Seeds: every suite case's scene.json and case.json, copied at configure time.
file(GLOB suite_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/validation/suite/*/scene.json)
file(GLOB suite_cases CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/validation/suite/*/case.json)
set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
file(REMOVE_RECURSE ${seeds})
foreach(f IN LISTS suite_scenes)
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(name ${d} NAME)
  configure_file(${f} ${seeds}/scene/${name}.json COPYONLY)
endforeach()
foreach(f IN LISTS suite_cases)
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(name ${d} NAME)
  configure_file(${f} ${seeds}/case/${name}.json COPYONLY)
endforeach()

# Hand-made seeds at the edges the checks guard (maps over POV-Ray's 256 entries, file
# names POV-Ray cannot read back, footprint filters, tessellation products, files outside a
# case's folder), beside the suite's.
file(GLOB extra_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*/*)
foreach(f IN LISTS extra_seeds)
  get_filename_component(d ${f} DIRECTORY)
  get_filename_component(kind ${d} NAME)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${seeds}/${kind}/extra_${name} COPYONLY)
endforeach()

# POV-Ray seeds: the suite's hand-written scenes and the standard include files.
file(GLOB suite_povs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/validation/suite/*/*.pov)
file(GLOB pov_includes /usr/share/povray-3.7/include/*.inc)
foreach(f IN LISTS suite_povs pov_includes)
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${seeds}/pov/${name} COPYONLY)
endforeach()

function(specula_fuzzer name seed_kind)
  add_executable(${name} ${name}.cpp)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} specula_warnings)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${name}> -DSECONDS=${SPECULA_FUZZ_SECONDS}
    -DSEEDS=${seeds}/${seed_kind} -DREGRESSIONS=${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR limit "${SPECULA_FUZZ_SECONDS} * 3 + 120")
  set_tests_properties(${name} PROPERTIES TIMEOUT ${limit} LABELS fuzz COST ${SPECULA_FUZZ_SECONDS})
endfunction()

specula_fuzzer(fuzz_scene_loader scene specula_sceneio)
specula_fuzzer(fuzz_translator scene specula_sceneio specula_translator)
specula_fuzzer(fuzz_case_reader case specula_validate)
specula_fuzzer(fuzz_pov_importer pov specula_importer specula_sceneio)
