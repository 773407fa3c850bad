# Scenarios: wiring backends, drivers and the stack into runs.
sws_library(scenarios_record
  SOURCES log_recorder.cc record_run.cc
  DEPS robot_sim_backend sim_driving stack_log worlds spdlog::spdlog)

# Localization runs on chair logs (sws localize).
sws_library(scenarios_localize
  SOURCES localize_run.cc
  DEPS stack_localization stack_perception stack_perception_2d stack_mapping stack_log worlds fmt::fmt nlohmann_json::nlohmann_json)
