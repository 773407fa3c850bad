#include "stack/perception/ground_plane_tracking.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace sws::perception {

GroundPlaneTracker::GroundPlaneTracker(const Plane& ideal, const GroundPlaneTrackingConfig& config)
    : config_(config), ideal_(ideal), plane_(ideal) {
  // A grid over the footprint, lifted onto the ideal plane.
  const int n = config.regularization_points;
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(n)))));
  if (n > 0 && std::abs(ideal.normal.z()) > 1e-6) {
    for (int i = 0; i < side; ++i) {
      for (int j = 0; j < side; ++j) {
        const double x = config.footprint_x0_m + (config.footprint_x1_m - config.footprint_x0_m) * (i + 0.5) / side;
        const double y = config.footprint_y0_m + (config.footprint_y1_m - config.footprint_y0_m) * (j + 0.5) / side;
        const double z = -(ideal.normal.x() * x + ideal.normal.y() * y + ideal.d) / ideal.normal.z();
        regularization_.emplace_back(x, y, z);
      }
    }
  }
}

double GroundPlaneTracker::Weight(const Eigen::Vector3d& p, const Plane& plane) const {
  const double f = std::abs(plane.Height(p));
  const double logistic =
      (1.0 - config_.alpha) / (1.0 + config_.beta * std::exp(config_.gamma_per_m * f - config_.delta)) + config_.alpha;
  const double x = p.x() / config_.g_reference_x_m;
  const double g = std::max(config_.g_min, std::min(1.0, x * x));
  return logistic * g;
}

const Plane& GroundPlaneTracker::Update(const std::vector<Eigen::Vector3d>& points) {
  // Eq. 17: one weighted least-squares plane (a weighted PCA), every point weighted against the
  // previous frame's plane; the reweighting is from frame to frame.
  const Plane previous = plane_;
  Plane current = previous;
  const double q_scale = regularization_.empty() ? 0.0 : config_.regularization_weight / static_cast<double>(regularization_.size());
  double total = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  const auto add = [&](const Eigen::Vector3d& p, double w) {
    total += w;
    mean += w * p;
    outer += w * p * p.transpose();
  };
  for (const Eigen::Vector3d& p : points) add(p, Weight(p, previous));
  for (const Eigen::Vector3d& q : regularization_) add(q, q_scale * Weight(q, previous));
  if (total > 0.0) {
    mean /= total;
    const Eigen::Matrix3d cov = outer / total - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
    Eigen::Vector3d normal = eig.eigenvectors().col(0);
    if (normal.dot(ideal_.normal) < 0) normal = -normal;
    current.normal = normal;
    current.d = -normal.dot(mean);
  }
  plane_ = current;
  obstacles_.clear();
  for (const Eigen::Vector3d& p : points)
    if (plane_.Height(p) > config_.obstacle_height_m) obstacles_.push_back(p);
  return plane_;
}

}  // namespace sws::perception
