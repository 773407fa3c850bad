# Sensor models: each turns the simulator's ground truth into what the device would report.
sws_library(sim_sensors
  SOURCES gps_model.cc imu_model.cc lidar_model.cc nodding_servo.cc sensor_suite.cc tof_camera_model.cc
          wheel_encoders.cc
  DEPS sim_raycast sim_simulation robot_spec worlds stack_msgs stack_common)
sws_test(sim_sensors_test
  SOURCES sensors_test.cc
  DEPS sim_sensors sim_simulation)
sws_test(sim_ranging_sensors_test
  SOURCES ranging_sensors_test.cc
  DEPS sim_sensors sim_model)
