# Documentation of Proximity_graphs (Doxygen, HTML in the build directory).
#
#   cmake --build <build> --target doc        -> <build>/doc/html/index.html
#   ctest -L doc                              -> doc_builds_without_warnings
#
# Both run doxygen with WARN_AS_ERROR = FAIL_ON_WARNINGS: any warning fails them.
# The target is not part of ALL.

find_package(Doxygen QUIET OPTIONAL_COMPONENTS dot)
# Class diagrams need Graphviz's dot; without it Doxygen would fail on every diagram.
if(DOXYGEN_DOT_FOUND)
  set(PG_HAVE_DOT YES)
else()
  set(PG_HAVE_DOT NO)
endif()
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: the 'doc' target and the documentation test are not available")
  return()
endif()

# The configuration for the `doc` target: HTML in <build>/doc/html.
set(PG_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

add_custom_target(doc
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Building the Proximity_graphs documentation (warnings are errors)"
  VERBATIM)

if(PROXIMITY_GRAPHS_BUILD_TESTS)
  # The same configuration with its own output directory, so that the test never races with the
  # `doc` target.
  set(PG_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/doc_test")
  file(MAKE_DIRECTORY ${PG_DOC_OUTPUT_DIR})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_test @ONLY)
  add_test(NAME doc_builds_without_warnings
           COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile_test
           WORKING_DIRECTORY ${PG_DOC_OUTPUT_DIR})
  set_tests_properties(doc_builds_without_warnings PROPERTIES LABELS "doc")
endif()
