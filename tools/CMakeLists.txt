# The proximity_graph command-line program.

find_package(Threads REQUIRED)

# Three translation units: the graphs, the training-set commands (edit, clean, classify) and the
# point-cloud surface commands (evaluate, project, intersect, mesh).
add_executable(proximity_graph proximity_graph.cpp classification_commands.cpp surface_commands.cpp)
target_link_libraries(proximity_graph PRIVATE pg_with_tbb Threads::Threads)
set_target_properties(proximity_graph PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

install(TARGETS proximity_graph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
