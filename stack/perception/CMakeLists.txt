# Perception shared by the trike and the chair (paper sections 4.2.2, 4.3, 5.3).

# 3D point clouds (sections 4.2.2, 5.3): ground removal, Euclidean clustering, pole gates, pole
# segmentation on the chair's sweeps, ground-plane tracking from its ToF cameras (IRLS, section 5.2). PCL headers
# stay in ground_removal.cc and euclidean_clustering_pcl.cc (they are slow to compile).
sws_library(stack_perception
  SOURCES ground_removal.cc euclidean_clustering_pcl.cc euclidean_clustering_voxel.cc pole_gates.cc sweep_pole_segmentation.cc ground_plane_tracking.cc
  DEPS stack_common Eigen3::Eigen pcl_common pcl_search pcl_kdtree pcl_sample_consensus pcl_segmentation)
sws_test(stack_perception_test
  SOURCES euclidean_clustering_test.cc ground_removal_test.cc pole_gates_test.cc sweep_pole_segmentation_test.cc ground_plane_tracking_test.cc
  DEPS stack_perception)

# 2D scans (section 4.3, the trike's rear lidar): RANSAC circle fit and the scan pole detector;
# the chair's nodding-lidar sweep aggregation (section 5.1.2); no PCL.
sws_library(stack_perception_2d
  SOURCES circle_fit.cc scan_pole_detector.cc sweep_aggregation.cc
  DEPS stack_common stack_msgs Eigen3::Eigen)
sws_test(stack_perception_2d_test
  SOURCES circle_fit_test.cc scan_pole_detector_test.cc sweep_aggregation_test.cc
  DEPS stack_perception_2d)
