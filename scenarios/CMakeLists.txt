# Scenarios: wiring backends, drivers and the stack into runs.
sws_library(scenarios_record
  SOURCES log_recorder.cc record_run.cc
  DEPS robot_sim_backend sim_driving stack_log worlds spdlog::spdlog)
