# The mapping pipeline of section 4 (server side): trike pose EKF, landmark maps, EKF-SLAM
# refinement, route network.
sws_library(stack_mapping
  SOURCES trike_pose_ekf.cc
  DEPS stack_common Eigen3::Eigen)
sws_test(stack_mapping_test
  SOURCES trike_pose_ekf_test.cc
  DEPS stack_mapping)
