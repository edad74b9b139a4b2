cmake_minimum_required(VERSION 3.16)
project(Proximity_graphs VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(PROXIMITY_GRAPHS_BUILD_TESTS "Build the test suite" ON)
option(PROXIMITY_GRAPHS_BUILD_EXAMPLES "Build the examples" ON)
option(PROXIMITY_GRAPHS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PROXIMITY_GRAPHS_BUILD_TOOLS "Build the proximity_graph command-line program" ON)
option(PROXIMITY_GRAPHS_BUILD_PYTHON "Build the Python module (needs pybind11 and numpy)" ON)
option(PROXIMITY_GRAPHS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # CGAL's dD kernels (Epick_d) need it
include(CGAL_Eigen3_support)
find_package(TBB QUIET)

if(PROXIMITY_GRAPHS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The header-only library target, exported for find_package(Proximity_graphs).
add_library(Proximity_graphs INTERFACE)
add_library(Proximity_graphs::Proximity_graphs ALIAS Proximity_graphs)
target_include_directories(Proximity_graphs INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Proximity_graphs INTERFACE cxx_std_17)
target_link_libraries(Proximity_graphs INTERFACE CGAL::CGAL CGAL::Eigen3_support)

# Internal convenience target: the library plus TBB when it is available.
add_library(pg_with_tbb INTERFACE)
target_link_libraries(pg_with_tbb INTERFACE Proximity_graphs)
if(TBB_FOUND)
  include(CGAL_TBB_support)
  target_link_libraries(pg_with_tbb INTERFACE CGAL::TBB_support)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Proximity_graphs EXPORT Proximity_graphsTargets)
install(EXPORT Proximity_graphsTargets NAMESPACE Proximity_graphs::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Proximity_graphs)
configure_package_config_file(cmake/Proximity_graphsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Proximity_graphsConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Proximity_graphs)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Proximity_graphsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Proximity_graphsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Proximity_graphsConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Proximity_graphs)

# Before the examples, whose add_test() calls need it.
if(PROXIMITY_GRAPHS_BUILD_TESTS)
  enable_testing()
endif()
if(PROXIMITY_GRAPHS_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(PROXIMITY_GRAPHS_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PROXIMITY_GRAPHS_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PROXIMITY_GRAPHS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(PROXIMITY_GRAPHS_BUILD_TESTS)
  add_subdirectory(test)
endif()
add_subdirectory(doc)
