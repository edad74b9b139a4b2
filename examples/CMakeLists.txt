# Every example is built and run as a test.
set(PG_EXAMPLES gabriel_graph_2 verify_graph_2 proximity_graphs_3 beta_skeleton_family sphere_of_influence_3 ellipsoidal_sphere_of_influence_3 training_set_editing_2 surface_section point_set_surface_3
    point_cloud_intersection)
foreach(ex ${PG_EXAMPLES})
  add_executable(${ex} ${ex}.cpp)
  target_link_libraries(${ex} PRIVATE pg_with_tbb)
  if(PROXIMITY_GRAPHS_BUILD_TESTS)
    add_test(NAME example_${ex} COMMAND ${ex} ${PROJECT_SOURCE_DIR}/data)
    set_tests_properties(example_${ex} PROPERTIES LABELS "example")
  endif()
endforeach()
