# World and robot in one MuJoCo model, stepped at a fixed time step.
sws_library(sim_simulation
  SOURCES collision_monitor.cc simulation.cc
  DEPS sim_vehicle sim_model worlds robot_spec stack_msgs)
sws_test(sim_simulation_test
  SOURCES simulation_test.cc
  DEPS sim_simulation)
