# Copyright (c) 2026 The Proximity_graphs project.
# This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
# the GNU General Public License as published by the Free Software Foundation, either version 3 of the
# License, or (at your option) any later version.
#
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Configures and builds the fuzz targets (targets/CMakeLists.txt) in BINARY_DIR with the compiler
# CXX, one compile job at a time. Run with cmake -P by the test fuzz.build, the setup of the
# smoke tests, and by scripts/fuzz.sh.

execute_process(
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/targets -B ${BINARY_DIR} -G ${GENERATOR}
          -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "configuring the fuzz targets failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BINARY_DIR} -j 1 RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "building the fuzz targets failed")
endif()
