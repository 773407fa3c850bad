// The pole validation gates of paper section 4.2.2 and the landmark signature (section 4.2.3).
// A cluster's covariance is decomposed (lambda1 >= lambda2 >= lambda3): the first eigenvector
// must lie near gravity, lambda2/lambda3 must be near 1 (width and depth alike) and
// lambda1/min(lambda2, lambda3) > 2 (at least twice as tall as wide). A side-looking scanner sees
// only the near half of a pole, so its depth spread is a fraction of its width and the "near 1"
// tolerance is wide; a plane strip or a flat face is still far outside it.
// One more gate the paper needed (its stationary-pedestrian false positives): people are narrow
// at the legs and wide at the torso, poles keep their cross-section up to any head or sign.
#pragma once

#include <Eigen/Core>
#include <string_view>

#include "stack/perception/euclidean_clustering.h"

namespace sws::perception {

struct PoleGateConfig {
  int min_points = 15;
  double max_axis_tilt_rad = 0.26;      // first eigenvector within 15 deg of gravity
  double max_lambda23_ratio = 15.0;     // lambda2/lambda3 "near 1" for half-seen cylinders
  double min_elongation = 2.0;          // lambda1 / min(lambda2, lambda3) > 2 (paper)
  double min_height_m = 0.4;            // vertical extent of the cluster
  double max_signature_m = 0.4;         // no landmark is wider (section 4.3)
  // People-shaped rejection: the torso band much wider than the legs band, on a cluster taller
  // than the torso band's top. A person reaches above it; the head of a double-headed parking
  // meter, 0.37 m wide at 1.0-1.3 m on a 0.09 m post, ends in it (city world 1003 lost a row of
  // eight such meters; the person-shaped clusters of tuning worlds 1-10 are 1.42-1.81 m tall).
  bool reject_person_shaped = true;
  double person_min_torso_width_m = 0.30;
  double person_max_leg_to_torso = 0.7;
  double person_min_height_m = 1.4;

  template <class A>
  void Visit(A& a) {
    a("min_points", min_points, {3, 1'000'000});
    a("max_axis_tilt_rad", max_axis_tilt_rad, {0.0, 1.6});
    a("max_lambda23_ratio", max_lambda23_ratio, {1.0, 1e6});
    a("min_elongation", min_elongation, {1.0, 1e6});
    a("min_height_m", min_height_m, {0.0, 10.0});
    a("max_signature_m", max_signature_m, {0.0, 10.0});
    a("reject_person_shaped", reject_person_shaped);
    a("person_min_torso_width_m", person_min_torso_width_m, {0.0, 2.0});
    a("person_max_leg_to_torso", person_max_leg_to_torso, {0.0, 1.0});
    a("person_min_height_m", person_min_height_m, {0.0, 10.0});
  }
};

struct ClusterShape {
  int points = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();  // lambda1 >= lambda2 >= lambda3 (m^2)
  double axis_tilt_rad = 0.0;   // angle between the first eigenvector and gravity
  double bottom_z_m = 0.0;
  double height_m = 0.0;        // vertical extent
  // Bounding box in the viewing frame: depth along the line of sight from the sensor, width
  // across it (robust extents: 2nd to 98th percentile).
  double width_m = 0.0;
  double depth_m = 0.0;
  double signature_m = 0.0;     // the radius estimate
  double leg_band_width_m = 0.0;    // width 0.2-0.7 m above the bottom (0: no points there)
  double torso_band_width_m = 0.0;  // width 1.0-1.4 m above the bottom
};

// Shape of `cluster` of `points`, seen from `viewpoint_xy` (the sensor, map frame).
ClusterShape DescribeCluster(const Points3& points, const Cluster& cluster, const Eigen::Vector2d& viewpoint_xy);

enum class GateVerdict { kPole, kTooFewPoints, kNotVertical, kNotRound, kNotElongated, kTooShort, kTooWide, kPersonShaped };
std::string_view GateVerdictName(GateVerdict v);

GateVerdict CheckPoleGates(const ClusterShape& shape, const PoleGateConfig& config);

// The pole's axis from the centroid of the half of it a scanner sees from viewpoint_xy: the
// centroid of a half-seen circle of radius r lies pi/4 r short of the axis along the sight line.
Eigen::Vector2d PoleAxis(const Eigen::Vector2d& centroid_xy, const Eigen::Vector2d& viewpoint_xy, double radius_m);

}  // namespace sws::perception
