#include "stack/mapping/landmark_map_v1.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

namespace sws::mapping {

LandmarkEstimate LandmarkFromRangeBearing(const Rigid2d& pose, const Eigen::Matrix3d& pose_covariance, double rho,
                                          double phi, const Eigen::Matrix2d& q) {
  const double theta = pose.rotation();
  const double c = std::cos(phi + theta), s = std::sin(phi + theta);
  LandmarkEstimate out;
  out.mean = pose.translation() + rho * Eigen::Vector2d(c, s);  // Eq. 9
  Eigen::Matrix2d h_q;                                           // Eq. 11
  h_q << c, -rho * s, s, rho * c;
  Eigen::Matrix<double, 2, 3> h_t;                               // Eq. 12
  h_t << 1, 0, -rho * s, 0, 1, rho * c;
  out.covariance = h_t * pose_covariance * h_t.transpose() + h_q * q * h_q.transpose();  // Eq. 13
  return out;
}

Eigen::Vector2d CandidateCentre(const LandmarkCandidate& c, bool correct_half_view_centroid) {
  return correct_half_view_centroid ? perception::PoleAxis(c.centroid_m.head<2>(), c.sensor_xy, c.signature_m)
                                    : Eigen::Vector2d(c.centroid_m.head<2>());
}

LandmarkMap BuildLandmarkMapV1(const std::vector<LandmarkCandidate>& input, const LandmarkMapV1Config& config,
                               std::vector<std::vector<int>>* members) {
  std::vector<const LandmarkCandidate*> candidates;
  for (const LandmarkCandidate& c : input) candidates.push_back(&c);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const LandmarkCandidate* a, const LandmarkCandidate* b) { return a->pose.stamp < b->pose.stamp; });
  const Eigen::Matrix2d q =
      Eigen::Vector2d(config.range_sigma_m * config.range_sigma_m, config.bearing_sigma_rad * config.bearing_sigma_rad)
          .asDiagonal();
  LandmarkMap map;
  std::vector<std::vector<int>> groups;  // per landmark, the indices in `input` of its candidates
  for (const LandmarkCandidate* c : candidates) {
    const Eigen::Vector2d centre = CandidateCentre(*c, config.correct_half_view_centroid);
    const Rigid2d pose = c->pose.MapFromBase2d();
    const Eigen::Vector2d local = pose.inverse() * centre;
    const double rho = local.norm(), phi = std::atan2(local.y(), local.x());
    const LandmarkEstimate e = LandmarkFromRangeBearing(pose, c->pose.Covariance2d(), rho, phi, q);

    // Two candidates one sensor saw apart in one window are two poles however close (a parking
    // meter 0.45 m from a lamp post).
    const auto seen_apart = [&](const std::vector<int>& group) {
      return std::any_of(group.begin(), group.end(), [&](int i) {
        const LandmarkCandidate& m = input[static_cast<size_t>(i)];
        return m.sensor == c->sensor && m.first_window <= c->last_window && c->first_window <= m.last_window;
      });
    };
    Landmark* same = nullptr;
    for (Landmark& l : map)
      if ((l.position_m - e.mean).norm() < config.merge_radius_m &&
          std::abs(l.signature_m - c->signature_m) <= config.merge_max_signature_difference_m &&
          (!same || (l.position_m - e.mean).norm() < (same->position_m - e.mean).norm()) &&
          !seen_apart(groups[static_cast<size_t>(l.id)]))
        same = &l;
    const int index = static_cast<int>(c - input.data());
    if (same) {
      groups[static_cast<size_t>(same->id)].push_back(index);
      // Information-weighted fusion of the two sightings.
      const Eigen::Matrix2d info_a = same->covariance_m2.inverse(), info_b = e.covariance.inverse();
      const Eigen::Matrix2d cov = (info_a + info_b).inverse();
      same->position_m = cov * (info_a * same->position_m + info_b * e.mean);
      same->covariance_m2 = cov;
      const double n = static_cast<double>(same->observations);
      same->signature_m = (same->signature_m * n + c->signature_m) / (n + 1);
      same->height_m = std::max(same->height_m, c->shape.height_m);
      ++same->observations;
      continue;
    }
    Landmark l;
    l.id = static_cast<int>(map.size());
    l.position_m = e.mean;
    l.covariance_m2 = e.covariance;
    l.signature_m = c->signature_m;
    l.observations = 1;
    l.height_m = c->shape.height_m;
    map.push_back(l);
    groups.push_back({index});
  }
  if (members) *members = std::move(groups);
  return map;
}

}  // namespace sws::mapping
