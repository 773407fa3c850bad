#include "stack/perception/sweep_pole_segmentation.h"

#include <cmath>

namespace sws::perception {

std::vector<SweepPole> SegmentSweepPoles(const Points3& sweep, const Eigen::Vector2d& lidar_xy,
                                         const SweepPoleSegmentationConfig& config, SweepSegmentationStats* stats) {
  Points3 near;
  const float r2 = static_cast<float>(config.max_range_m * config.max_range_m);
  const Eigen::Vector2f lidar = lidar_xy.cast<float>();
  for (const Eigen::Vector3f& p : sweep)
    if (p.z() >= config.min_height_m && (p.head<2>() - lidar).squaredNorm() <= r2) near.push_back(p);
  const std::vector<Cluster> clusters = EuclideanClustersVoxel(near, config.clustering);
  std::vector<SweepPole> poles;
  for (const Cluster& c : clusters) {
    const ClusterShape shape = DescribeCluster(near, c, lidar_xy);
    if (CheckPoleGates(shape, config.gates) != GateVerdict::kPole) continue;
    const Eigen::Vector2d axis = PoleAxis(shape.centroid.head<2>(), lidar_xy, shape.signature_m);
    SweepPole pole;
    pole.z << axis.norm(), std::atan2(axis.y(), axis.x()), shape.signature_m;
    pole.shape = shape;
    poles.push_back(pole);
  }
  if (stats) {
    stats->points += static_cast<int>(near.size());
    stats->clusters += static_cast<int>(clusters.size());
    stats->poles += static_cast<int>(poles.size());
  }
  return poles;
}

}  // namespace sws::perception
