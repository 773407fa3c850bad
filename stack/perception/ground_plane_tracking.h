// Ground-plane tracking by iteratively reweighted least squares from the chair's ToF cameras
// (paper section 5.2, Eq. 16-18). The plane Pi_k: a x + b y + c z + d = 0 (unit normal, base
// frame) minimizes
//   sum_i W(p_i, Pi_k-1) (n . p_i + d)^2 + sum_j W(q_j, Pi_k-1) (n . q_j + d)^2        (Eq. 17)
// over the camera's points p_i and points q_j sampled from the ideal plane the extrinsics give
// (the regularization that holds the plane when little ground is in view), with the weight
//   W(p, Pi) = [(1 - alpha) / (1 + beta exp(gamma f(p, Pi) - delta)) + alpha] g(p)      (Eq. 18)
// a logistic of the point's distance f to the previous plane times g, which grows with the
// point's forward distance x to offset the denser returns up close. Each frame is one weighted
// PCA; the reweighting is from frame to frame (the plane changes slowly against the cameras'
// 7 Hz). Points more than
// obstacle_height_m above the plane are the obstacles the costmap will use.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "stack/common/config.h"

namespace sws::perception {

struct GroundPlaneTrackingConfig {
  // Eq. 18: the weight falls from 1 to alpha around f = delta / gamma (5 cm).
  double alpha = 0.01;
  double beta = 1.0;
  double gamma_per_m = 100.0;
  double delta = 5.0;
  double g_reference_x_m = 2.0;  // g(p) = min(1, (x / g_reference_x_m)^2), at least g_min
  double g_min = 0.05;
  // The regularization: regularization_points points on the ideal plane over the footprint
  // [x0, x1] x [y0, y1] of the cameras, together weighing as much as regularization_weight
  // ground points on the plane. A frame of ground (2,500 points, most of them near, where g is
  // small) weighs about 750 and leads; a frame of only a wall puts about 75 points near the
  // plane, and at 250 the ideal plane holds against them (at 150 it creeps 10 cm up the wall in
  // 5 frames). Where the tracked plane has left the ideal one (a grade far ahead), the
  // regularization points weigh alpha and pull little.
  int regularization_points = 100;
  double footprint_x0_m = 0.5, footprint_x1_m = 5.0, footprint_y0_m = -2.0, footprint_y1_m = 2.0;
  double regularization_weight = 250.0;
  double obstacle_height_m = 0.05;

  template <class A>
  void Visit(A& a) {
    a("alpha", alpha, {0.0, 1.0});
    a("beta", beta, {0.0, 1e6});
    a("gamma_per_m", gamma_per_m, {0.0, 1e6});
    a("delta", delta, {-1e6, 1e6});
    a("g_reference_x_m", g_reference_x_m, {0.01, 100.0});
    a("g_min", g_min, {0.0, 1.0});
    a("regularization_points", regularization_points, {0, 100000});
    a("footprint_x0_m", footprint_x0_m, {-100.0, 100.0});
    a("footprint_x1_m", footprint_x1_m, {-100.0, 100.0});
    a("footprint_y0_m", footprint_y0_m, {-100.0, 100.0});
    a("footprint_y1_m", footprint_y1_m, {-100.0, 100.0});
    a("regularization_weight", regularization_weight, {0.0, 1e6});
    a("obstacle_height_m", obstacle_height_m, {0.0, 10.0});
  }
};

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing up
  double d = 0.0;                                     // normal . p + d = 0 on the plane
  double Height(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

class GroundPlaneTracker {
 public:
  // ideal: the ground plane the cameras' extrinsics give (base frame: usually z = 0).
  explicit GroundPlaneTracker(const Plane& ideal, const GroundPlaneTrackingConfig& config = {});

  // One camera frame (points in the base frame): the new plane estimate.
  const Plane& Update(const std::vector<Eigen::Vector3d>& points);
  // The points of the last frame standing more than obstacle_height_m above the plane.
  const std::vector<Eigen::Vector3d>& obstacles() const { return obstacles_; }
  const Plane& plane() const { return plane_; }

  // Eq. 18 for a point against a plane.
  double Weight(const Eigen::Vector3d& p, const Plane& plane) const;

 private:
  GroundPlaneTrackingConfig config_;
  Plane ideal_, plane_;
  std::vector<Eigen::Vector3d> regularization_;
  std::vector<Eigen::Vector3d> obstacles_;
};

}  // namespace sws::perception
