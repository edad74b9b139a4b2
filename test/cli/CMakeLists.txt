# Tests of the proximity_graph command-line program: run_cli_tests.sh runs the program on small
# inputs and checks exit status, messages and output. One CTest test per case.
# compare_outputs.sh, which compares the output of two builds of the program byte for byte, is
# not a test here: it needs a second program (see its first lines).

if(NOT TARGET proximity_graph)
  message(STATUS "NOTICE: the proximity_graph program is not built; its tests are skipped")
  return()
endif()

find_program(PROXIMITY_GRAPHS_BASH bash)
if(NOT PROXIMITY_GRAPHS_BASH)
  message(STATUS "NOTICE: bash not found; the tests of proximity_graph are skipped")
  return()
endif()

set(PROXIMITY_GRAPH_CLI_TEST_CASES
  format_edges
  format_json
  format_ply
  format_svg
  format_svg_needs_2d
  output_file
  graphs_square_centre
  delaunay_cocircular
  input_3d
  few_points
  exact_input
  stdin
  comments_and_blank_lines
  mesh_input
  duplicates_merge
  duplicates_error
  bad_nan
  bad_inf
  bad_token
  bad_mixed_dimensions
  bad_dimension
  bad_empty
  bad_missing_file
  bad_command_line
  bad_unknown_option
  bad_missing_argument
  bad_beta
  sig_line
  rsig_line
  esig
  sig_prune
  sig_prune_formats
  sig_duplicates
  udg_line
  udg_exact
  knn_line
  knn_ties
  ncn_line
  knn_formats
  any_dimension
  any_dimension_formats
  bad_r
  bad_prune
  bad_radius
  bad_k
  bad_graph_options
  failed_run_leaves_no_file
  help
  sample_data_2d
  sample_data_3d
  edit_line
  edit_output_csv
  clean_line
  classify_line
  training_sets_bundled
  bad_training_sets
  surface_evaluate_project
  surface_graph
  surface_intersect
  surface_mesh
  bad_surface_input)

# The cases of the files cases_*.sh (one per subject), found by their function names.
file(GLOB PROXIMITY_GRAPH_CLI_CASE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases_*.sh)
foreach(cases_file IN LISTS PROXIMITY_GRAPH_CLI_CASE_FILES)
  file(STRINGS ${cases_file} case_lines REGEX "^case_[A-Za-z0-9_]+\\(\\)")
  foreach(line IN LISTS case_lines)
    string(REGEX REPLACE "^case_([A-Za-z0-9_]+)\\(\\).*" "\\1" case_name "${line}")
    list(APPEND PROXIMITY_GRAPH_CLI_TEST_CASES ${case_name})
  endforeach()
endforeach()

foreach(case IN LISTS PROXIMITY_GRAPH_CLI_TEST_CASES)
  add_test(NAME cli.${case}
           COMMAND ${PROXIMITY_GRAPHS_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_tests.sh
                   $<TARGET_FILE:proximity_graph> ${CMAKE_CURRENT_SOURCE_DIR}/../../data ${case})
  set_tests_properties(cli.${case} PROPERTIES LABELS "cli" TIMEOUT 120 SKIP_RETURN_CODE 77)
endforeach()
