# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Assembles the seed corpus of each fuzz target in OUTPUT_DIR/<target>/ from
# - the handmade seeds of FUZZ_DIR/seeds/<target>/ and the inputs of the findings fixed so far,
#   FUZZ_DIR/findings/<target>/ (so that every run checks them again);
# - the sample files of SOURCE_DIR/data: the whole lines of their first 4 KiB for the point text and
#   table targets; for the mesh target, the OFF scans cut to their first vertices with the counts
#   made to match, and the same vertices as an ASCII PLY file (a file cut anywhere else would only
#   be refused for its counts); for the number target, the distinct tokens of their first lines;
# - for the mesh target, the binary PLY files that MAKE_BINARY_SEEDS writes.
# Run with cmake -P by the target seed_corpus of targets/CMakeLists.txt.

set(head_bytes 4096)
set(mesh_vertices 48)
set(max_number_tokens 48)

# The whole lines of the first head_bytes bytes of `file`.
function(read_head file out)
  file(READ ${file} content LIMIT ${head_bytes})
  file(SIZE ${file} size)
  if(size GREATER head_bytes)
    string(FIND "${content}" "\n" last REVERSE)
    if(last GREATER 0)
      math(EXPR keep "${last} + 1")
      string(SUBSTRING "${content}" 0 ${keep} content)
    endif()
  endif()
  set(${out} "${content}" PARENT_SCOPE)
endfunction()

function(copy_head file dir)
  get_filename_component(base ${file} NAME)
  read_head(${file} content)
  file(WRITE ${dir}/data_${base} "${content}")
endfunction()

# An OFF file of the first vertices of the OFF file `file` (x y z lines right after the counts),
# and an ASCII PLY file of the same vertices.
function(mesh_seeds file dir)
  get_filename_component(base ${file} NAME_WE)
  read_head(${file} content)
  string(REGEX MATCHALL "[^\n]*\n" lines "${content}")
  set(number "[-+]?[0-9.]+([eE][-+]?[0-9]+)?")
  set(state keyword)
  set(vertices "")
  set(count 0)
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "" OR line MATCHES "^#")
      continue()
    endif()
    if(state STREQUAL "keyword")
      if(NOT line MATCHES "^OFF$")
        return()   # the counts on the keyword line, or another keyword: not cut here
      endif()
      set(state counts)
    elseif(state STREQUAL "counts")
      set(state vertices)
    elseif(line MATCHES "^${number}[ \t]+${number}[ \t]+${number}$" AND count LESS mesh_vertices)
      string(APPEND vertices "${line}\n")
      math(EXPR count "${count} + 1")
    else()
      break()
    endif()
  endforeach()
  if(count EQUAL 0)
    return()
  endif()
  file(WRITE ${dir}/data_${base}.off "OFF\n${count} 0 0\n${vertices}")
  file(WRITE ${dir}/data_${base}.ply
       "ply\nformat ascii 1.0\ncomment the first vertices of ${base}.off\nelement vertex ${count}\n"
       "property float x\nproperty float y\nproperty float z\nend_header\n${vertices}")
endfunction()

# One file per distinct token of the first lines of `files`.
function(number_seeds dir)
  set(tokens "")
  foreach(file IN LISTS ARGN)
    file(STRINGS ${file} lines LIMIT_COUNT 4 LIMIT_INPUT ${head_bytes})
    foreach(line IN LISTS lines)
      if(line MATCHES "^[#%@]")
        continue()
      endif()
      string(REGEX MATCHALL "[^ \t,]+" found "${line}")
      list(APPEND tokens ${found})
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES tokens)
  list(LENGTH tokens n)
  if(n GREATER max_number_tokens)
    list(SUBLIST tokens 0 ${max_number_tokens} tokens)
  endif()
  set(i 0)
  foreach(token IN LISTS tokens)
    math(EXPR i "${i} + 1")
    file(WRITE ${dir}/data_token_${i} "${token}")
  endforeach()
endfunction()

file(GLOB data_point_text ${SOURCE_DIR}/data/*.txt ${SOURCE_DIR}/data/scans/*.xyz)
file(GLOB data_table ${SOURCE_DIR}/data/classification/*.csv ${SOURCE_DIR}/data/classification/*.arff)
file(GLOB data_mesh_off ${SOURCE_DIR}/data/scans/*.off)
file(GLOB data_mesh_ply ${SOURCE_DIR}/data/scans/*.ply)

foreach(target IN LISTS TARGETS)
  set(dir ${OUTPUT_DIR}/${target})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  file(GLOB seeds ${FUZZ_DIR}/seeds/${target}/* ${FUZZ_DIR}/findings/${target}/*)
  if(seeds)
    file(COPY ${seeds} DESTINATION ${dir})
  endif()
  if(target STREQUAL "point_text" OR target STREQUAL "table")
    foreach(f IN LISTS data_${target})
      copy_head(${f} ${dir})
    endforeach()
  elseif(target STREQUAL "numbers")
    number_seeds(${dir} ${data_point_text} ${data_table})
  elseif(target STREQUAL "mesh")
    foreach(f IN LISTS data_mesh_off)
      mesh_seeds(${f} ${dir})
    endforeach()
    foreach(f IN LISTS data_mesh_ply)
      copy_head(${f} ${dir})
    endforeach()
    execute_process(COMMAND ${MAKE_BINARY_SEEDS} ${dir} RESULT_VARIABLE result)
    if(NOT result EQUAL 0)
      message(FATAL_ERROR "make_binary_seeds failed: ${result}")
    endif()
  endif()
  file(GLOB corpus ${dir}/*)
  list(LENGTH corpus n)
  message(STATUS "seed corpus of ${target}: ${n} files")
endforeach()
