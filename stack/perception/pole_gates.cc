#include "stack/perception/pole_gates.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace sws::perception {

namespace {

// The 2nd-98th percentile spread of `values` (destroys their order).
double RobustExtent(std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const size_t lo = values.size() / 50, hi = values.size() - 1 - values.size() / 50;
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double a = values[lo];
  std::nth_element(values.begin(), values.begin() + hi, values.end());
  return values[hi] - a;
}

}  // namespace

ClusterShape DescribeCluster(const Points3& points, const Cluster& cluster, const Eigen::Vector2d& viewpoint_xy) {
  ClusterShape s;
  s.points = static_cast<int>(cluster.size());
  if (cluster.empty()) return s;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double zmin = 1e300, zmax = -1e300;
  for (int i : cluster) {
    const Eigen::Vector3d p = points[i].cast<double>();
    sum += p;
    zmin = std::min(zmin, p.z());
    zmax = std::max(zmax, p.z());
  }
  s.centroid = sum / static_cast<double>(cluster.size());
  s.bottom_z_m = zmin;
  s.height_m = zmax - zmin;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : cluster) {
    const Eigen::Vector3d d = points[i].cast<double>() - s.centroid;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(cluster.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);  // ascending eigenvalues
  s.eigenvalues = Eigen::Vector3d(eig.eigenvalues()(2), eig.eigenvalues()(1), eig.eigenvalues()(0)).cwiseMax(0.0);
  s.axis_tilt_rad = std::acos(std::min(1.0, std::abs(eig.eigenvectors().col(2).z())));

  // Viewing frame: depth along the sight line to the centroid, width across it.
  Eigen::Vector2d sight = s.centroid.head<2>() - viewpoint_xy;
  sight = sight.norm() > 1e-9 ? sight.normalized() : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-sight.y(), sight.x());
  std::vector<double> along_values, across_values, legs, torso;
  along_values.reserve(cluster.size());
  across_values.reserve(cluster.size());
  for (int i : cluster) {
    const Eigen::Vector2d xy = points[i].head<2>().cast<double>();
    const double a = across.dot(xy);
    along_values.push_back(sight.dot(xy));
    across_values.push_back(a);
    const double h = points[i].z() - zmin;
    if (h >= 0.2 && h <= 0.7) legs.push_back(a);
    if (h >= 1.0 && h <= 1.4) torso.push_back(a);
  }
  s.depth_m = RobustExtent(along_values);
  s.width_m = RobustExtent(across_values);
  s.leg_band_width_m = RobustExtent(legs);
  s.torso_band_width_m = RobustExtent(torso);
  // The paper's signature is min(width, depth)/2 of the bounding box; seen from one side the
  // depth covers only the near half of the pole, so the width alone gives the radius.
  s.signature_m = s.width_m / 2;
  return s;
}

std::string_view GateVerdictName(GateVerdict v) {
  switch (v) {
    case GateVerdict::kPole: return "pole";
    case GateVerdict::kTooFewPoints: return "too_few_points";
    case GateVerdict::kNotVertical: return "not_vertical";
    case GateVerdict::kNotRound: return "not_round";
    case GateVerdict::kNotElongated: return "not_elongated";
    case GateVerdict::kTooShort: return "too_short";
    case GateVerdict::kTooWide: return "too_wide";
    case GateVerdict::kPersonShaped: return "person_shaped";
  }
  return "unknown";
}

GateVerdict CheckPoleGates(const ClusterShape& s, const PoleGateConfig& c) {
  if (s.points < c.min_points) return GateVerdict::kTooFewPoints;
  if (s.axis_tilt_rad > c.max_axis_tilt_rad) return GateVerdict::kNotVertical;
  const double l1 = s.eigenvalues(0), l2 = s.eigenvalues(1), l3 = std::max(s.eigenvalues(2), 1e-12);
  if (l2 / l3 > c.max_lambda23_ratio) return GateVerdict::kNotRound;
  if (l1 / std::max(std::min(l2, l3), 1e-12) <= c.min_elongation) return GateVerdict::kNotElongated;
  if (s.height_m < c.min_height_m) return GateVerdict::kTooShort;
  if (s.signature_m > c.max_signature_m) return GateVerdict::kTooWide;
  if (c.reject_person_shaped && s.height_m > c.person_min_height_m && s.torso_band_width_m >= c.person_min_torso_width_m &&
      s.leg_band_width_m > 0.0 && s.leg_band_width_m <= c.person_max_leg_to_torso * s.torso_band_width_m)
    return GateVerdict::kPersonShaped;
  return GateVerdict::kPole;
}

Eigen::Vector2d PoleAxis(const Eigen::Vector2d& centroid_xy, const Eigen::Vector2d& viewpoint_xy, double radius_m) {
  const Eigen::Vector2d sight = centroid_xy - viewpoint_xy;
  if (sight.norm() <= 1e-6) return centroid_xy;
  return centroid_xy + sight.normalized() * (M_PI / 4.0) * radius_m;
}

}  // namespace sws::perception
