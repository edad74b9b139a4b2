# Property tests: the library against an exact brute-force oracle (test/oracle) on
# generated inputs (test/generators). The oracle uses GMP rationals through gmpxx.

find_package(Catch2 REQUIRED)
find_library(PG_GMPXX_LIBRARY NAMES gmpxx REQUIRED)
find_library(PG_GMP_LIBRARY NAMES gmp REQUIRED)
find_path(PG_GMPXX_INCLUDE_DIR NAMES gmpxx.h REQUIRED)

set(pg_property_tests
  test_oracle_selftest   # the oracle checked by itself (hand-worked cases, exact LP, CGAL triangulations)
  test_properties_2      # 2D: library == oracle, invariants
  test_properties_3)     # 3D: library == oracle, invariants

foreach(name IN LISTS pg_property_tests)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/..
    ${PG_GMPXX_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE pg_with_tbb Catch2::Catch2 ${PG_GMPXX_LIBRARY} ${PG_GMP_LIBRARY})
endforeach()

add_test(NAME property.oracle_selftest COMMAND test_oracle_selftest)
set_tests_properties(property.oracle_selftest PROPERTIES LABELS "property;oracle")

foreach(dim 2 3)
  add_test(NAME property.${dim}d COMMAND test_properties_${dim} "[${dim}d]~[named]")
  add_test(NAME property.${dim}d.named COMMAND test_properties_${dim} "[named]")
  set_tests_properties(property.${dim}d property.${dim}d.named PROPERTIES LABELS "property;${dim}d" TIMEOUT 600)
endforeach()

# The radius-based graphs (r-SIG, unit disk graph, k nearest neighbours) in 2D, 3D and 5D, the
# lune graphs and the EMST of Point_d in 4, 8 and 16 dimensions and its Delaunay graph in 4, 5 and
# 6, classification, editing and cleaning in 2D, 3D and 5D (CGAL's dD kernels, which the
# library target brings Eigen for), and verify_graph() in 2D and 3D. One executable each, one
# CTest test per dimension.
foreach(spec "test_influence_graphs;influence;2 3 5" "test_properties_dd;dd;4 5 6 8 16"
             "test_classification;classification;2 3 5"
             "test_ellipsoidal_influence;ellipsoidal;2 3 5"
             "test_verify;verify;2 3")
  list(GET spec 0 name)
  list(GET spec 1 label)
  list(GET spec 2 dims)
  separate_arguments(dims)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/..
    ${PG_GMPXX_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE pg_with_tbb Catch2::Catch2 ${PG_GMPXX_LIBRARY} ${PG_GMP_LIBRARY})
  foreach(dim IN LISTS dims)
    add_test(NAME property.${label}.${dim}d COMMAND ${name} "[${dim}d]")
    set_tests_properties(property.${label}.${dim}d PROPERTIES LABELS "property;${label};${dim}d" TIMEOUT 600)
  endforeach()
endforeach()
