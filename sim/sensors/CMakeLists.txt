# Sensor models: each turns the simulator's ground truth into what the device would report.
sws_library(sim_sensors
  SOURCES gps_model.cc imu_model.cc wheel_encoders.cc
  DEPS robot_spec worlds stack_msgs stack_common)
sws_test(sim_sensors_test
  SOURCES sensors_test.cc
  DEPS sim_sensors sim_simulation)
