# The proximity_graph command-line program.

find_package(Threads REQUIRED)

# Six translation units: the small main, the graph commands, the training-set commands (edit,
# clean, classify), the point-cloud surface commands (evaluate, project, intersect, mesh), the
# intersection of two clouds (intersect-clouds) and verify.
add_executable(proximity_graph
  proximity_graph.cpp
  commands/graph_commands.cpp
  commands/classification_commands.cpp
  commands/surface_commands.cpp
  commands/intersection_command.cpp
  commands/verify_command.cpp)
target_include_directories(proximity_graph PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(proximity_graph PRIVATE pg_with_tbb Threads::Threads)
set_target_properties(proximity_graph PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

install(TARGETS proximity_graph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
