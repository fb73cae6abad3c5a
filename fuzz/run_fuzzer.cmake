# SPDX-License-Identifier: Apache-2.0
# One bounded fuzz run (fuzz/CMakeLists.txt): replay every input in REGRESSIONS, then fuzz for
# SECONDS from the seeds in SEEDS, new inputs going to a fresh WORK/corpus. A crash, a leak, a
# sanitizer finding, an input slower than 10 s or one needing over 2 GB fails the test; the
# input is kept in WORK (crash-*, timeout-*, oom-*) to become a regression test.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus)
set(limits -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 -artifact_prefix=${WORK}/)

file(GLOB replays ${REGRESSIONS}/*)
list(FILTER replays EXCLUDE REGEX "/\\.[^/]*$")  # .gitkeep
if(replays)
  execute_process(COMMAND ${FUZZER} ${limits} ${replays} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a regression input in ${REGRESSIONS} fails again (exit ${rc})")
  endif()
endif()

execute_process(COMMAND ${FUZZER} ${limits} -max_total_time=${SECONDS} -print_final_stats=1
  ${WORK}/corpus ${SEEDS} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  file(GLOB found ${WORK}/crash-* ${WORK}/timeout-* ${WORK}/oom-* ${WORK}/leak-*)
  message(FATAL_ERROR "${FUZZER} found a failing input (exit ${rc}): ${found}")
endif()
