# SPDX-License-Identifier: Apache-2.0
# The renderer under ThreadSanitizer, in a tree configured with SPECULA_SANITIZE=thread
# (dev.sh's build-tsan). Scenes: textures, bump and environment maps read lazily by the
# threads (env_combined), procedural patterns with reflections (proc_showcase), area lights
# and glass (bump_glass).
if("thread" IN_LIST SPECULA_SANITIZE)
  set(tsan_env "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
  add_executable(specula_tsan_render tsan_render.cpp)
  target_link_libraries(specula_tsan_render PRIVATE specula_sceneio specula_renderer
    specula_imaging TBB::tbb specula_warnings)
  target_include_directories(specula_tsan_render PRIVATE ${PROJECT_SOURCE_DIR})
  set(suite ${PROJECT_SOURCE_DIR}/validation/suite)
  add_test(NAME tsan_render_four_threads COMMAND specula_tsan_render 4
    ${suite}/env_combined/scene.json ${suite}/proc_showcase/scene.json
    ${suite}/bump_glass/scene.json)
  set_tests_properties(tsan_render_four_threads PROPERTIES TIMEOUT 600 ENVIRONMENT "${tsan_env}")

  # The tile loop's annotations hide TBB's hand-overs and nothing more: a clean loop passes,
  # and a race between blocks is still reported.
  add_executable(specula_tsan_tiles tsan_tiles.cpp)
  target_link_libraries(specula_tsan_tiles PRIVATE specula_renderer TBB::tbb specula_warnings)
  target_include_directories(specula_tsan_tiles PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME tsan_tiles_clean COMMAND specula_tsan_tiles clean)
  add_test(NAME tsan_tiles_race_is_reported COMMAND specula_tsan_tiles race)
  set_tests_properties(tsan_tiles_clean tsan_tiles_race_is_reported PROPERTIES TIMEOUT 120
    ENVIRONMENT "${tsan_env}")
  set_tests_properties(tsan_tiles_race_is_reported PROPERTIES
    PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race")
endif()
