// RANSAC ground plane with PCL's SACSegmentation; one of the few files that include PCL headers.
#include "stack/perception/ground_removal.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace sws::perception {

std::optional<GroundPlane> FitGroundPlane(const Points3& points, const GroundRemovalConfig& config) {
  if (points.size() < 3) return std::nullopt;
  // "No plane" is an expected outcome here, not an error for PCL to print.
  static const bool quiet = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)quiet;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) (*cloud)[i] = pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z());
  pcl::SACSegmentation<pcl::PointXYZ> sac(/*random=*/false);  // fixed seed: deterministic
  sac.setOptimizeCoefficients(true);
  sac.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
  sac.setAxis(Eigen::Vector3f::UnitZ());
  sac.setEpsAngle(config.max_tilt_rad);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(config.distance_threshold_m);
  sac.setMaxIterations(config.max_iterations);
  sac.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (inliers.indices.size() < 3 || coefficients.values.size() != 4) return std::nullopt;
  GroundPlane plane;
  Eigen::Vector3d n(coefficients.values[0], coefficients.values[1], coefficients.values[2]);
  double d = coefficients.values[3];
  const double norm = n.norm();
  if (norm <= 0) return std::nullopt;
  n /= norm;
  d /= norm;
  if (n.z() < 0) {
    n = -n;
    d = -d;
  }
  if (std::acos(std::min(1.0, n.z())) > config.max_tilt_rad) return std::nullopt;
  plane.normal = n;
  plane.offset = d;
  plane.inliers = static_cast<int>(inliers.indices.size());
  return plane;
}

bool AboveGround(const std::optional<GroundPlane>& plane, const Eigen::Vector3f& p, const GroundRemovalConfig& config) {
  if (!plane) return true;
  const double h = plane->HeightOf(p);
  return h >= config.min_height_m && h <= config.max_height_m;
}

Points3 RemoveGround(const Points3& points, const GroundRemovalConfig& config, std::optional<GroundPlane>* plane_out) {
  const std::optional<GroundPlane> plane = FitGroundPlane(points, config);
  if (plane_out) *plane_out = plane;
  Points3 kept;
  kept.reserve(points.size());
  for (const Eigen::Vector3f& p : points)
    if (AboveGround(plane, p, config)) kept.push_back(p);
  return kept;
}

}  // namespace sws::perception
