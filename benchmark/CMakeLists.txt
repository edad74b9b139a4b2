# Benchmarks print machine-readable `key=value` lines; they are built but not run by the tests.
add_executable(benchmark_proximity_graphs benchmark_proximity_graphs.cpp)
target_link_libraries(benchmark_proximity_graphs PRIVATE pg_with_tbb)
add_executable(baseline_triangulation_edges baseline_triangulation_edges.cpp)
target_link_libraries(baseline_triangulation_edges PRIVATE CGAL::CGAL)

# The sphere-of-influence, unit disk and k-NN benchmark; its nanoflann baseline is optional.
add_executable(benchmark_influence_graphs benchmark_influence_graphs.cpp)
target_link_libraries(benchmark_influence_graphs PRIVATE pg_with_tbb)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NANOFLANN_INCLUDE_DIR)
  target_include_directories(benchmark_influence_graphs PRIVATE ${NANOFLANN_INCLUDE_DIR})
  target_compile_definitions(benchmark_influence_graphs PRIVATE PG_HAVE_NANOFLANN)
else()
  message(STATUS "nanoflann.hpp not found: benchmark_influence_graphs runs without its nanoflann baseline")
endif()

# The triangulation-free Gabriel graph, RNG and EMST of Point_d, on random and bundled data.
add_executable(benchmark_lune_graphs_d benchmark_lune_graphs_d.cpp)
target_link_libraries(benchmark_lune_graphs_d PRIVATE pg_with_tbb)
target_compile_definitions(benchmark_lune_graphs_d PRIVATE PG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Editing and cleaning of training sets, evaluated by cross-validated 1-NN on data/classification.
add_executable(evaluate_editing evaluate_editing.cpp)
target_link_libraries(evaluate_editing PRIVATE pg_with_tbb)
target_include_directories(evaluate_editing PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_compile_definitions(evaluate_editing PRIVATE PG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The closed-form smallest eigenpair of 3x3 covariance matrices against Eigen's solvers.
add_executable(benchmark_eigen_solver benchmark_eigen_solver.cpp)
target_link_libraries(benchmark_eigen_solver PRIVATE Proximity_graphs)
