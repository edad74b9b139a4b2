find_package(Catch2 2 REQUIRED)

# Unit tests of the predicates, parameters and API surface (several kernels and point ranges).
add_executable(test_api test_main.cpp test_headers.cpp test_predicates.cpp test_api.cpp test_influence_api.cpp test_table_reader.cpp
                        test_classification_api.cpp test_surface.cpp test_surface_mesh.cpp test_graph_kinds.cpp
                        test_intersection.cpp)
target_link_libraries(test_api PRIVATE pg_with_tbb Catch2::Catch2)
target_compile_definitions(test_api PRIVATE PG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
add_test(NAME api COMMAND test_api "~[kitten]")
set_tests_properties(api PROPERTIES LABELS "unit")
# The intersection's property test on 200 poses of the bundled kitten scan.
add_test(NAME intersection.kitten COMMAND test_api "[kitten]")
set_tests_properties(intersection.kitten PROPERTIES LABELS "unit;property")

# The layers of the headers: every #include of the library against the table of the manual's
# Architecture section (no tool, benchmark or example includes internal/); the self-test shows
# that the check reports each kind of violation.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME architecture_layers
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --root ${PROJECT_SOURCE_DIR})
  add_test(NAME architecture_layers_selftest
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py --self-test)
  set_tests_properties(architecture_layers architecture_layers_selftest PROPERTIES LABELS "architecture")
else()
  message(STATUS "NOTICE: python3 not found; the architecture tests are skipped")
endif()

foreach(dir property cli fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# A downstream project finds the installed package with find_package(Proximity_graphs).
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_and_find_package PROPERTIES LABELS "install")
