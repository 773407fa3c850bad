// What the real-data benchmarks share to score maps and trajectories: error statistics and
// least-squares rigid alignment in 2D (weighted, and Huber-robust by IRLS).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/common/statistics.h"

namespace sws::bench {

inline double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5))];
}

// Weighted least-squares rigid transform g_from_p minimising sum w |g - T p|^2 (w empty: all 1).
inline Rigid2d FitRigid(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& g,
                        const std::vector<double>& w = {}) {
  const auto weight = [&](size_t i) { return w.empty() ? 1.0 : w[i]; };
  double wsum = 0;
  Eigen::Vector2d pc = Eigen::Vector2d::Zero(), gc = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    wsum += weight(i);
    pc += weight(i) * p[i];
    gc += weight(i) * g[i];
  }
  pc /= wsum;
  gc /= wsum;
  double cross = 0, dot = 0;  // sum w (p x g) and w (p . g) of the centred points
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[i] - pc, b = g[i] - gc;
    cross += weight(i) * (a.x() * b.y() - a.y() * b.x());
    dot += weight(i) * a.dot(b);
  }
  const double theta = std::atan2(cross, dot);
  return Rigid2d(gc - Eigen::Rotation2Dd(theta) * pc, theta);
}

// Huber IRLS rigid alignment (delta in metres), started from least squares.
inline Rigid2d FitRigidRobust(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& g, double delta) {
  std::vector<double> w(p.size(), 1.0);
  Rigid2d t = FitRigid(p, g, w);
  for (int iteration = 0; iteration < 30; ++iteration) {
    for (size_t i = 0; i < p.size(); ++i) {
      const double r = (g[i] - t * p[i]).norm();
      w[i] = r <= delta ? 1.0 : delta / r;
    }
    t = FitRigid(p, g, w);
  }
  return t;
}

}  // namespace sws::bench
