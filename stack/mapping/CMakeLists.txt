# The mapping pipeline of section 4 (server side): trike pose EKF, landmark maps, EKF-SLAM
# refinement, route network.
sws_library(stack_mapping
  SOURCES trike_pose_ekf.cc ekf_slam.cc
          trike_log.cc pose_track.cc trike_pose_estimation.cc landmark_segmentation.cc landmark_map_v1.cc
          anchors_file.cc map_files.cc map_evaluation.cc map_refinement.cc pose_landmark_graph.cc map_smoothing.cc map_quality.cc fence_rows.cc map_builder.cc
          annotations_file.cc route_generation.cc route_files.cc route_evaluation.cc
  DEPS stack_common stack_io stack_log stack_localization stack_perception stack_perception_2d Eigen3::Eigen nlohmann_json::nlohmann_json)
sws_test(stack_mapping_test
  SOURCES trike_pose_ekf_test.cc ekf_slam_test.cc landmark_map_v1_test.cc pose_track_test.cc pose_landmark_graph_test.cc
          route_generation_test.cc annotations_file_test.cc landmark_segmentation_test.cc fence_rows_test.cc map_quality_test.cc
          map_files_test.cc
  DEPS stack_mapping)
