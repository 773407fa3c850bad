// Landmark map v1.0 (paper section 4.2.3, Eq. 9-14): each candidate becomes [rho, phi, s] from the
// trike's 2D pose when it was seen, and then a mean (Eq. 9) and covariance (Eq. 13) in the map
// frame, with the lidar's noise (Eq. 10-11) and the pose's uncertainty (Eq. 12) propagated.
#pragma once

#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/mapping/landmark.h"
#include "stack/mapping/landmark_segmentation.h"

namespace sws::mapping {

struct LandmarkMapV1Config {
  double range_sigma_m = 0.03;      // sigma_rho of Eq. 10: lidar noise plus centroid scatter
  double bearing_sigma_rad = 0.01;  // sigma_phi of Eq. 10
  // A side scanner sees the near half of a pole, whose centroid lies pi/4 of a radius short of the
  // axis along the line of sight; move it back.
  bool correct_half_view_centroid = true;
  double merge_radius_m = 0.5;      // candidates from both lidars or both ends of a loop this close are one landmark
  // ... when their signatures differ by at most this much (the signature's scatter for one pole
  // is under 1 cm): a street sign 0.45 m from a lamp post stays a landmark of its own.
  double merge_max_signature_difference_m = 0.04;

  template <class A>
  void Visit(A& a) {
    a("range_sigma_m", range_sigma_m, {0.0, 10.0});
    a("bearing_sigma_rad", bearing_sigma_rad, {0.0, 1.0});
    a("correct_half_view_centroid", correct_half_view_centroid);
    a("merge_radius_m", merge_radius_m, {0.0, 10.0});
    a("merge_max_signature_difference_m", merge_max_signature_difference_m, {0.0, 10.0});
  }
};

// Eq. 9 and Eq. 13: a landmark at range rho and bearing phi (rad, in the trike frame) from `pose`
// (map_from_base, 2D) whose covariance is `pose_covariance` (x, y, theta), with lidar noise
// Q = diag(sigma_rho^2, sigma_phi^2).
struct LandmarkEstimate {
  Eigen::Vector2d mean;
  Eigen::Matrix2d covariance;
};
LandmarkEstimate LandmarkFromRangeBearing(const Rigid2d& pose, const Eigen::Matrix3d& pose_covariance, double rho,
                                          double phi, const Eigen::Matrix2d& q);

// The pole's axis in the map frame (xy) from a candidate's centroid: with the half-view
// correction, moved pi/4 of its radius away from the lidar along the line of sight.
Eigen::Vector2d CandidateCentre(const LandmarkCandidate& c, bool correct_half_view_centroid);

// M_v1 (Eq. 14) from the candidates of all side lidars; ids count from 0 in time order.
// members, when given, receives per landmark the indices of the candidates fused into it.
LandmarkMap BuildLandmarkMapV1(const std::vector<LandmarkCandidate>& candidates, const LandmarkMapV1Config& config,
                               std::vector<std::vector<int>>* members = nullptr);

}  // namespace sws::mapping
