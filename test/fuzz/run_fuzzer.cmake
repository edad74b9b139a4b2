# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Runs the fuzz target FUZZER on the seed corpus CORPUS in WORK_DIR, for SECONDS seconds or for RUNS
# executions (the seeds included). The corpus is copied to WORK_DIR/corpus first, emptied before
# unless KEEP_CORPUS is set (then a longer run goes on from the inputs the last one found);
# libFuzzer adds the inputs it finds to the copy. Prints
# "fuzz target=NAME executions=N crashes=0|1"; a crash, a broken property, a sanitizer report, a
# leak or a hang fails, the input being kept in WORK_DIR/artifacts/ and the log in WORK_DIR/log.txt.
# Run with cmake -P by the smoke tests of CTest and by scripts/fuzz.sh.

get_filename_component(name ${FUZZER} NAME)
string(REGEX REPLACE "^fuzz_" "" name "${name}")
if(NOT KEEP_CORPUS)
  file(REMOVE_RECURSE ${WORK_DIR})
endif()
file(REMOVE_RECURSE ${WORK_DIR}/artifacts)
file(MAKE_DIRECTORY ${WORK_DIR}/corpus ${WORK_DIR}/artifacts)
file(GLOB seeds ${CORPUS}/*)
if(seeds)
  file(COPY ${seeds} DESTINATION ${WORK_DIR}/corpus)
endif()

if(DEFINED RUNS)
  set(limit -runs=${RUNS})
elseif(DEFINED SECONDS)
  set(limit -max_total_time=${SECONDS})
else()
  message(FATAL_ERROR "run_fuzzer.cmake needs SECONDS or RUNS")
endif()

# Inputs up to 8 KiB: enough for every structure of the formats, small enough to be fast. A run
# longer than 10 s on one input is a hang.
# The output goes to the log as it comes, so that a long run can be followed (tail -f).
execute_process(
  COMMAND ${FUZZER} ${limit} -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
          -artifact_prefix=${WORK_DIR}/artifacts/ ${WORK_DIR}/corpus
  RESULT_VARIABLE result
  OUTPUT_FILE ${WORK_DIR}/log.txt
  ERROR_FILE ${WORK_DIR}/log.txt)
file(READ ${WORK_DIR}/log.txt output)

set(executions 0)
if(output MATCHES "stat::number_of_executed_units: ([0-9]+)")
  set(executions ${CMAKE_MATCH_1})
elseif(output MATCHES "Done ([0-9]+) runs")
  set(executions ${CMAKE_MATCH_1})
endif()
file(GLOB kept ${WORK_DIR}/artifacts/*)
if(result EQUAL 0 AND NOT kept)
  message("fuzz target=${name} executions=${executions} crashes=0")
else()
  string(LENGTH "${output}" length)
  if(length GREATER 6000)
    math(EXPR from "${length} - 6000")
    string(SUBSTRING "${output}" ${from} -1 output)
  endif()
  message("${output}")
  message("fuzz target=${name} executions=${executions} crashes=1")
  # The next run empties WORK_DIR: the input and the log are also kept beside it, by time.
  string(TIMESTAMP stamp "%Y%m%d-%H%M%S")
  set(failed ${WORK_DIR}-failed-${stamp})
  file(MAKE_DIRECTORY ${failed})
  file(COPY ${WORK_DIR}/log.txt ${kept} DESTINATION ${failed})
  message(FATAL_ERROR "the fuzz target ${name} failed (status ${result}); input and log kept in ${failed}")
endif()
