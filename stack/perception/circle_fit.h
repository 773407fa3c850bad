// Robust 2D circle fit: RANSAC over point triples, then a geometric least-squares (Gauss-Newton)
// refinement on the inliers. Deterministic: small sets try every triple, larger ones draw
// triples from a RandomStream seeded by the config, so the same points give the same circle.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "stack/common/config.h"

namespace sws::perception {

struct CircleFitConfig {
  double inlier_distance_m = 0.02;  // a point is an inlier when | |p - c| - r | <= this
  int max_hypotheses = 200;         // triples tried; every triple when there are no more than this
  double max_radius_m = 5.0;        // hypotheses with a larger radius are skipped (walls: near-collinear)
  int refine_iterations = 10;       // Gauss-Newton steps on the inliers
  uint64_t seed = 1;                // of the triple draws

  template <class A>
  void Visit(A& a) {
    a("inlier_distance_m", inlier_distance_m, {1e-6, 1.0});
    a("max_hypotheses", max_hypotheses, {1, 100000});
    a("max_radius_m", max_radius_m, {1e-3, 1000.0});
    a("refine_iterations", refine_iterations, {0, 100});
    a("seed", seed);
  }
};

struct Circle {
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();
  double radius_m = 0.0;
  double inlier_fraction = 0.0;  // inliers of the refined circle / all points
  double rms_m = 0.0;            // rms geometric residual | |p - c| - r | over the inliers
  int inlier_count = 0;
};

// The circle through three points; nullopt when they are (nearly) collinear.
std::optional<Circle> CircleThrough(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

// Geometric least-squares circle through `points` (at least 3), started from `initial`.
Circle RefineCircle(const std::vector<Eigen::Vector2d>& points, const Circle& initial, int iterations);

// The robust fit; nullopt with fewer than 3 points or when no triple gives a circle within
// max_radius_m.
std::optional<Circle> FitCircle(const std::vector<Eigen::Vector2d>& points, const CircleFitConfig& config = {});

}  // namespace sws::perception
