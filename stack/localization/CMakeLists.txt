# Localization of section 5 (client side): odometry and motion models, the particle filter.
sws_library(stack_localization
  SOURCES bicycle_model.cc velocity_motion_model.cc pole_observation.cc
  DEPS stack_common Eigen3::Eigen)
sws_test(stack_localization_test
  SOURCES bicycle_model_test.cc velocity_motion_model_test.cc pole_observation_test.cc
  DEPS stack_localization)
