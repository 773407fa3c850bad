# The person driving: follows the loop or a route between destinations from ground truth.
sws_library(sim_driving
  SOURCES route_driver.cc
  DEPS worlds robot_spec stack_msgs stack_common)
sws_test(sim_driving_test
  SOURCES route_driver_test.cc
  DEPS sim_driving sim_simulation)
