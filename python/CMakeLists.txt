# The Python module `proximity_graphs`: a pure-Python layer (proximity_graphs/*.py) over the
# compiled extension `_core` (src/). Built when pybind11 and an interpreter that can import numpy
# are found, into ${CMAKE_BINARY_DIR}/python/proximity_graphs, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import proximity_graphs"
# works after the build; `cmake --install` puts the package into the interpreter's site directory.
#
# The interpreter: PROXIMITY_GRAPHS_PYTHON if given, else the first of /usr/bin/python3 (Debian's,
# which python3-numpy and python3-pytest install into) and the python3 found on PATH that imports
# numpy. A version manager's python3 can come first on PATH without numpy: it is passed over.

if(PROXIMITY_GRAPHS_SANITIZE)
  # An extension built with the sanitizers cannot be loaded by an interpreter built without them.
  message(STATUS "NOTICE: the Python module is not built in a sanitizer build")
  return()
endif()

set(PROXIMITY_GRAPHS_PYTHON "" CACHE FILEPATH "The Python interpreter to build the module for (default: one that imports numpy)")

set(candidates ${PROXIMITY_GRAPHS_PYTHON} /usr/bin/python3)
find_program(PROXIMITY_GRAPHS_PATH_PYTHON3 NAMES python3)
if(PROXIMITY_GRAPHS_PATH_PYTHON3)
  list(APPEND candidates ${PROXIMITY_GRAPHS_PATH_PYTHON3})
endif()
set(python "")
foreach(candidate IN LISTS candidates)
  if(EXISTS "${candidate}")
    execute_process(COMMAND "${candidate}" -c "import numpy"
                    RESULT_VARIABLE imports_numpy OUTPUT_QUIET ERROR_QUIET)
    if(imports_numpy EQUAL 0)
      set(python "${candidate}")
      break()
    endif()
  endif()
endforeach()
if(NOT python)
  message(STATUS "NOTICE: no Python interpreter that imports numpy; the Python module is not built")
  return()
endif()

# pybind11's classic Python search, pointed at that interpreter.
set(PYTHON_EXECUTABLE "${python}" CACHE FILEPATH "" FORCE)
set(PYBIND11_FINDPYTHON OFF)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "NOTICE: pybind11 not found (Debian: pybind11-dev); the Python module is not built")
  return()
endif()
message(STATUS "Python module for ${python}")
set(PROXIMITY_GRAPHS_PYTHON_EXECUTABLE "${python}" PARENT_SCOPE)
set(PROXIMITY_GRAPHS_PYTHON_EXECUTABLE "${python}")

set(package_dir ${CMAKE_BINARY_DIR}/python/proximity_graphs)

# One unit per family of library calls, so that the CGAL templates compile in parallel. No
# link-time optimisation (pybind11's default in Release): it relinks all of CGAL's templates in
# one serial step that takes minutes.
pybind11_add_module(_core MODULE NO_EXTRAS
  src/module.cpp
  src/graphs_inexact.cpp
  src/graphs_exact.cpp
  src/verify_inexact.cpp
  src/verify_exact.cpp
  src/training.cpp
  src/surface.cpp)
target_link_libraries(_core PRIVATE pg_with_tbb)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                                       CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

set(python_sources __init__.py _arguments.py _results.py __init__.pyi py.typed)
set(copied)
foreach(f IN LISTS python_sources)
  add_custom_command(OUTPUT ${package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/proximity_graphs/${f} ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proximity_graphs/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(python ALL DEPENDS _core ${copied})

# cmake --install: into the interpreter's site directory, relative to the install prefix (for
# Debian's python3 and the default prefix /usr/local: lib/python3.X/dist-packages).
execute_process(
  COMMAND "${python}" -c
    "import os, sys, sysconfig\np = sysconfig.get_path('platlib')\nfor base in ('/usr/local', sys.prefix):\n    if p.startswith(base + '/'):\n        p = os.path.relpath(p, base)\n        break\nprint(p)"
  OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(PROXIMITY_GRAPHS_PYTHON_INSTALL_DIR "${site_dir}" CACHE PATH "Where cmake --install puts the Python package (relative: to the prefix)")
install(TARGETS _core LIBRARY DESTINATION ${PROXIMITY_GRAPHS_PYTHON_INSTALL_DIR}/proximity_graphs COMPONENT python)
foreach(f IN LISTS python_sources)
  install(FILES proximity_graphs/${f} DESTINATION ${PROXIMITY_GRAPHS_PYTHON_INSTALL_DIR}/proximity_graphs COMPONENT python)
endforeach()

# The tests: pytest (Debian's python3-pytest) through that interpreter, one CTest test per file.
if(PROXIMITY_GRAPHS_BUILD_TESTS)
  execute_process(COMMAND "${python}" -c "import pytest" RESULT_VARIABLE has_pytest OUTPUT_QUIET ERROR_QUIET)
  if(NOT has_pytest EQUAL 0)
    message(STATUS "NOTICE: ${python} cannot import pytest (Debian: python3-pytest); the Python tests are skipped")
    return()
  endif()
  # The comparisons with the program need it; without it those tests skip.
  set(program "")
  if(TARGET proximity_graph)
    set(program $<TARGET_FILE:proximity_graph>)
  endif()
  foreach(t graphs verify training surface arguments)
    add_test(NAME python.${t}
             COMMAND "${python}" -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${t}.py)
    set_tests_properties(python.${t} PROPERTIES LABELS python ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PROXIMITY_GRAPH=${program};PROXIMITY_GRAPHS_DATA=${PROJECT_SOURCE_DIR}/data")
  endforeach()
  # cmake --install of the component into a scratch prefix gives an importable package.
  set(scratch ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  add_test(NAME python.install
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${scratch}/${PROXIMITY_GRAPHS_PYTHON_INSTALL_DIR}
                   sh -c "rm -rf '${scratch}' && '${CMAKE_COMMAND}' --install '${CMAKE_BINARY_DIR}' --component python --prefix '${scratch}' > /dev/null && cd / && '${python}' -c 'import proximity_graphs as pg, sys; assert pg.__file__.startswith(sys.argv[1]), pg.__file__; print(pg.gabriel_graph([[0, 0], [1, 0], [0, 1]]).tolist())' '${scratch}'")
  set_tests_properties(python.install PROPERTIES LABELS "python;install" PASS_REGULAR_EXPRESSION "\\[\\[0, 1\\], \\[0, 2\\], \\[1, 2\\]\\]")
  # The example, when scipy is there (Debian: python3-scipy).
  add_test(NAME python.example_verify_scipy_gabriel
           COMMAND "${python}" ${PROJECT_SOURCE_DIR}/examples/python/verify_scipy_gabriel.py)
  set_tests_properties(python.example_verify_scipy_gabriel PROPERTIES LABELS "python;example"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    PASS_REGULAR_EXPRESSION "open Gabriel graph: candidate 261 edges, true 342: 81 missing, 0 extra.*closed Gabriel graph: candidate 261 edges, true 180: 0 missing, 81 extra.*as Delaunay triangulation edges: True")
endif()
