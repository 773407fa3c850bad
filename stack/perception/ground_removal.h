// Ground removal by RANSAC (paper section 4.2.2): fit the dominant near-horizontal plane of a
// window of points and keep what stands on it.
#pragma once

#include <optional>

#include "stack/perception/euclidean_clustering.h"

namespace sws::perception {

struct GroundRemovalConfig {
  double distance_threshold_m = 0.05;   // RANSAC inlier band
  double max_tilt_rad = 0.2;            // plane normal within this of +z (8.5 % grades are 0.085)
  int max_iterations = 200;
  double min_height_m = 0.06;           // keep points at least this far above the plane ...
  // ... and at most this far: below tree crowns (from 2 m up) and sign plates, above people's heads
  double max_height_m = 1.9;

  template <class A>
  void Visit(A& a) {
    a("distance_threshold_m", distance_threshold_m, {0.001, 1.0});
    a("max_tilt_rad", max_tilt_rad, {0.0, 1.5});
    a("max_iterations", max_iterations, {1, 100000});
    a("min_height_m", min_height_m, {0.0, 10.0});
    a("max_height_m", max_height_m, {0.0, 100.0});
  }
};

struct GroundPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double offset = 0.0;                                // normal . p + offset = 0 on the plane
  int inliers = 0;
  double HeightOf(const Eigen::Vector3f& p) const { return normal.dot(p.cast<double>()) + offset; }
};

// The plane, or nullopt when fewer than three points or no plane within the tilt limit. PCL's
// SACSegmentation with its fixed seed: the same points give the same plane.
std::optional<GroundPlane> FitGroundPlane(const Points3& points, const GroundRemovalConfig& config);

// True for a point between min_height_m and max_height_m above the plane (every point when there
// is no plane).
bool AboveGround(const std::optional<GroundPlane>& plane, const Eigen::Vector3f& p, const GroundRemovalConfig& config);

// The points between min_height_m and max_height_m above the plane (the street below a curb
// goes too); all points when there is no plane.
Points3 RemoveGround(const Points3& points, const GroundRemovalConfig& config, std::optional<GroundPlane>* plane = nullptr);

}  // namespace sws::perception
