# The simulation backend: the simulated robot behind the driver interfaces.
sws_library(robot_sim_backend
  SOURCES sim_backend.cc sim_sink.cc
  DEPS robot_drivers sim_sensors sim_simulation)
sws_test(robot_sim_backend_test
  SOURCES sim_backend_test.cc
  DEPS robot_sim_backend)
