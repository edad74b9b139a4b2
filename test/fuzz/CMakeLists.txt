# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Fuzz tests of the input readers of the proximity_graph program (tools/number_parsing.h,
# point_reader.h, table_reader.h, mesh_file_reader.h) with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer. The targets need clang++-14, so they have a build of their own
# (targets/), made in <this binary dir>/fuzz-build by the test fuzz.build; the smoke tests
# fuzz.<target> then run each target for a short while on a copy of its seed corpus, and fail on a
# crash, a broken property of a reader's result, a sanitizer report or a hang. The seed corpus
# holds the inputs of the findings fixed so far (findings/), so that each smoke test checks them
# again. scripts/fuzz.sh runs the targets longer.
# Without clang++-14 and its libFuzzer (Debian: clang-14 libfuzzer-14-dev libclang-rt-14-dev) the
# tests are skipped.

find_program(PG_FUZZ_CXX NAMES clang++-14)
if(NOT PG_FUZZ_CXX)
  message(STATUS "NOTICE: clang++-14 not found; the fuzz tests are skipped")
  return()
endif()

# Whether clang++-14 links a fuzz target with both sanitizers (the runtimes are packaged apart).
set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe)
file(WRITE ${probe_dir}/probe.cpp
     "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }\n")
execute_process(
  COMMAND ${PG_FUZZ_CXX} -fsanitize=fuzzer,address,undefined ${probe_dir}/probe.cpp -o ${probe_dir}/probe
  RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
if(NOT probe_result EQUAL 0)
  message(STATUS "NOTICE: ${PG_FUZZ_CXX} cannot link libFuzzer with ASan and UBSan; the fuzz tests are skipped")
  return()
endif()

set(PG_FUZZ_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/fuzz-build)
# Seconds each smoke test fuzzes.
set(PG_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds each fuzz smoke test runs its target")

add_test(NAME fuzz.build
         COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PG_FUZZ_BUILD_DIR} -DCXX=${PG_FUZZ_CXX}
                 "-DGENERATOR=${CMAKE_GENERATOR}" -P ${CMAKE_CURRENT_SOURCE_DIR}/build_targets.cmake)
set_tests_properties(fuzz.build PROPERTIES LABELS "fuzz" FIXTURES_SETUP fuzz_targets TIMEOUT 1800)

set(targets numbers point_text table)
if(EXISTS ${PROJECT_SOURCE_DIR}/tools/mesh_file_reader.h)
  list(APPEND targets mesh)
endif()
foreach(name IN LISTS targets)
  add_test(NAME fuzz.${name}
           COMMAND ${CMAKE_COMMAND} -DFUZZER=${PG_FUZZ_BUILD_DIR}/fuzz_${name}
                   -DCORPUS=${PG_FUZZ_BUILD_DIR}/corpus/${name} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/smoke/${name}
                   -DSECONDS=${PG_FUZZ_SMOKE_SECONDS} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" FIXTURES_REQUIRED fuzz_targets TIMEOUT 300)
endforeach()
