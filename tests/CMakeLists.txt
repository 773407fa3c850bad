# Cross-module integration tests. Unit tests sit beside their code.
sws_test(world_model_test
  SOURCES world_model_test.cc
  DEPS worlds sim_model)

# The command line's contract for bad input: message, exit code, no output left behind.
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_input_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_generate_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/generate_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_record_log_clip COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/record_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Importing the real ACFR sets (skipped when ../shared/datasets is absent).
add_test(NAME cli_import_datasets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/import_test.sh $<TARGET_FILE:sws> ${PROJECT_SOURCE_DIR}/../shared/datasets
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_import_datasets PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_map_build_eval COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/map_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_localize COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/localize_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_scenario_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/scenario_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_import_range_bearing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/range_bearing_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_calibrate COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/calibrate_test.sh $<TARGET_FILE:sws>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
