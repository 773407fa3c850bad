// Distance from a point to a line segment in the plane.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace sws {

// Distance from p to the segment ab (to a when a == b).
inline double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

}  // namespace sws
