# Robot descriptions (wheelchair.yaml, trike.yaml), driver interfaces and backends.
sws_library(robot_spec
  SOURCES robot_spec.cc
  DEPS stack_common fmt::fmt)
target_compile_definitions(robot_spec PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sws_test(robot_spec_test
  SOURCES robot_spec_test.cc
  DEPS robot_spec)
