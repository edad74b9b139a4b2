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

# The point-cloud surface: evaluation and projection rates as the cloud grows (a noisy torus).
add_executable(benchmark_surface benchmark_surface.cpp)
target_link_libraries(benchmark_surface PRIVATE Proximity_graphs)

# The point-cloud surface on scans: projection accuracy on the noisy Stanford bunny against its mesh
# (data/scans/fetched, see scripts/fetch_scan_data.sh) and residuals on the bundled kitten.
add_executable(evaluate_surface_scans evaluate_surface_scans.cpp)
target_link_libraries(evaluate_surface_scans PRIVATE Proximity_graphs)
target_compile_definitions(evaluate_surface_scans PRIVATE PG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Its optional baseline: PCL's moving least squares. VTK, an optional dependency of PCL's surface
# module, is kept out: it is not needed here, and Debian's VTK configuration fails without MPI.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL QUIET COMPONENTS common search surface)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)
if(PCL_FOUND)
  target_include_directories(evaluate_surface_scans SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(evaluate_surface_scans PRIVATE ${PCL_LIBRARIES})
  target_compile_definitions(evaluate_surface_scans PRIVATE PG_HAVE_PCL)
else()
  message(STATUS "PCL not found: evaluate_surface_scans runs without its PCL moving least squares baseline")
endif()

# The point-cloud surface: accuracy and reliability of projection() for queries off the sampled surface
# (noisy sphere, torus and Stanford bunny, and held-out ellipsoid and small sphere) against the exact surfaces.
add_executable(evaluate_projection evaluate_projection.cpp)
target_link_libraries(evaluate_projection PRIVATE Proximity_graphs)
target_compile_definitions(evaluate_projection PRIVATE PG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# The ellipsoidal r-sphere-of-influence graph against the r-SIG on close sheets (two noisy planes,
# held-out concentric spheres and curved sheets): edges joining the sheets, components per sheet,
# a parameter sweep, the build time at 1e6 points and projections of the surface built on either graph.
add_executable(benchmark_ellipsoidal_sheets benchmark_ellipsoidal_sheets.cpp)
target_link_libraries(benchmark_ellipsoidal_sheets PRIVATE Proximity_graphs)

add_executable(benchmark_verify benchmark_verify.cpp)
target_link_libraries(benchmark_verify PRIVATE Proximity_graphs)

# The intersection of two point-cloud surfaces: query time against the number of points (paths on
# the fly, precomputed, exhaustive), coverage against the number of samples, precise points,
# detection around touching, and random poses of the bundled scans.
add_executable(benchmark_intersection benchmark_intersection.cpp)
target_link_libraries(benchmark_intersection PRIVATE pg_with_tbb)
target_compile_definitions(benchmark_intersection PRIVATE PG_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_include_directories(benchmark_intersection PRIVATE ${PROJECT_SOURCE_DIR}/test)
