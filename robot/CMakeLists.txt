# Robot descriptions (wheelchair.yaml, trike.yaml), driver interfaces and backends.
sws_library(robot_spec
  SOURCES robot_spec.cc footprint.cc
  DEPS stack_common fmt::fmt Eigen3::Eigen)
target_compile_definitions(robot_spec PRIVATE SWS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sws_test(robot_spec_test
  SOURCES robot_spec_test.cc
  DEPS robot_spec)

# Driver interfaces (header-only) and their contract checks.
add_library(robot_drivers INTERFACE)
target_include_directories(robot_drivers INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(robot_drivers INTERFACE stack_msgs robot_spec)

add_subdirectory(backends/sim)
