# Benchmarks print machine-readable `key=value` lines; they are built but not run by the tests.
add_executable(benchmark_proximity_graphs benchmark_proximity_graphs.cpp)
target_link_libraries(benchmark_proximity_graphs PRIVATE pg_with_tbb)
add_executable(baseline_triangulation_edges baseline_triangulation_edges.cpp)
target_link_libraries(baseline_triangulation_edges PRIVATE CGAL::CGAL)
