# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The fuzz targets of the input readers of the proximity_graph program: a build of its own, with
# clang++-14, libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer, apart from the project's
# build (configured and built by the test fuzz.build of test/fuzz/CMakeLists.txt, or by
# scripts/fuzz.sh, through test/fuzz/build_targets.cmake). Each target is one translation unit that
# includes only the reader it tests. The target seed_corpus assembles corpus/<target>/ from
# test/fuzz/seeds/<target>/, test/fuzz/findings/<target>/, the beginnings of the sample files of
# data/ and the binary PLY files of make_binary_seeds.

cmake_minimum_required(VERSION 3.16)
project(Proximity_graphs_fuzz_targets CXX)

get_filename_component(PG_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
get_filename_component(PG_SOURCE_DIR ${PG_FUZZ_DIR}/../.. ABSOLUTE)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_library(PG_FUZZ_GMP NAMES gmp REQUIRED)
find_library(PG_FUZZ_MPFR NAMES mpfr REQUIRED)
find_path(PG_FUZZ_EIGEN3_DIR NAMES signature_of_eigen3_matrix_library PATH_SUFFIXES eigen3 REQUIRED)

# Every sanitizer report stops the run, so that libFuzzer keeps the input.
set(PG_FUZZ_SANITIZERS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

set(PG_FUZZ_TARGETS numbers point_text table)
if(EXISTS ${PG_SOURCE_DIR}/tools/mesh_file_reader.h)
  list(APPEND PG_FUZZ_TARGETS mesh)
else()
  message(STATUS "NOTICE: tools/mesh_file_reader.h not found; the target fuzz_mesh is not built")
endif()

foreach(name IN LISTS PG_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PG_SOURCE_DIR}/tools ${PG_SOURCE_DIR}/include)
  target_compile_options(fuzz_${name} PRIVATE -O1 -g -fno-omit-frame-pointer -Wall -Wextra ${PG_FUZZ_SANITIZERS})
  target_link_options(fuzz_${name} PRIVATE ${PG_FUZZ_SANITIZERS})
  target_link_libraries(fuzz_${name} PRIVATE ${PG_FUZZ_MPFR} ${PG_FUZZ_GMP})
endforeach()
# The exact coordinates of the graph commands come with the d-dimensional kernels, which need Eigen.
target_include_directories(fuzz_point_text SYSTEM PRIVATE ${PG_FUZZ_EIGEN3_DIR})
target_compile_definitions(fuzz_point_text PRIVATE CGAL_EIGEN3_ENABLED)

add_executable(make_binary_seeds ${PG_FUZZ_DIR}/make_binary_seeds.cpp)

add_custom_target(seed_corpus ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PG_SOURCE_DIR} -DFUZZ_DIR=${PG_FUZZ_DIR}
                           -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/corpus "-DTARGETS=${PG_FUZZ_TARGETS}"
                           -DMAKE_BINARY_SEEDS=$<TARGET_FILE:make_binary_seeds>
                           -P ${PG_FUZZ_DIR}/collect_seeds.cmake
  DEPENDS make_binary_seeds
  COMMENT "Assembling the seed corpus of the fuzz targets"
  VERBATIM)
