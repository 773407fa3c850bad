configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/stack/common/version.h @ONLY)
sws_library(stack_common
  SOURCES config.cc error.cc map_frame.cc random.cc
  DEPS Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt sws_geographiclib)
sws_test(stack_common_test
  SOURCES angle_test.cc config_test.cc map_frame_test.cc random_test.cc rigid_transform_test.cc time_test.cc
  DEPS stack_common)
