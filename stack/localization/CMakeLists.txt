# Localization of section 5 (client side): odometry and motion models, the pole observation
# (Eq. 20), the landmark grid and the Rao-Blackwellized particle filter (section 5.4).
sws_library(stack_localization
  SOURCES bicycle_model.cc velocity_motion_model.cc pole_observation.cc landmark_grid.cc pole_particle_filter.cc reanchoring.cc wheel_gyro_odometry.cc
    range_bearing_robot.cc ekf_localization.cc sighting_window.cc health_window.cc
  DEPS stack_common stack_msgs Eigen3::Eigen)
sws_test(stack_localization_test
  SOURCES bicycle_model_test.cc velocity_motion_model_test.cc pole_observation_test.cc pole_particle_filter_test.cc wheel_gyro_odometry_test.cc
    ekf_localization_test.cc sighting_window_test.cc health_window_test.cc reanchoring_test.cc
  DEPS stack_localization)
