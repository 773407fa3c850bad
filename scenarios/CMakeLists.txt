# Scenarios: wiring backends, drivers and the stack into runs.
sws_library(scenarios_record
  SOURCES log_recorder.cc record_run.cc
  DEPS robot_sim_backend sim_driving stack_log worlds spdlog::spdlog)

# Localization runs on chair logs (sws localize).
sws_library(scenarios_localize
  SOURCES localize_run.cc landmark_subset.cc localization_score.cc sensor_faults.cc range_bearing_calibration.cc map_ground_truth.cc
  DEPS stack_localization stack_perception stack_perception_2d stack_mapping stack_log worlds fmt::fmt nlohmann_json::nlohmann_json)

# Scenario files and their runs (sws run).
sws_library(scenarios_run
  SOURCES false_landmarks.cc scenario_run.cc scenario_spec.cc
  DEPS scenarios_localize scenarios_record stack_mapping worlds fmt::fmt nlohmann_json::nlohmann_json)

sws_test(scenarios_test
  SOURCES landmark_subset_test.cc map_from_memory_test.cc record_run_test.cc scenario_spec_test.cc sensor_faults_test.cc range_bearing_calibration_test.cc
  DEPS scenarios_run scenarios_localize sim_range_bearing stack_import)
