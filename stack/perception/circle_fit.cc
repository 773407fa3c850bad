#include "stack/perception/circle_fit.h"

#include <Eigen/Dense>
#include <cmath>

#include "stack/common/random.h"

namespace sws::perception {

namespace {

// Inliers of a circle and their summed squared residuals.
struct Score {
  int inliers = 0;
  double sum_squared = 0.0;
  bool BetterThan(const Score& o) const {
    return inliers > o.inliers || (inliers == o.inliers && sum_squared < o.sum_squared);
  }
};

Score ScoreCircle(const std::vector<Eigen::Vector2d>& points, const Circle& c, double inlier_distance) {
  Score s;
  for (const Eigen::Vector2d& p : points) {
    const double r = std::abs((p - c.centre_m).norm() - c.radius_m);
    if (r <= inlier_distance) {
      ++s.inliers;
      s.sum_squared += r * r;
    }
  }
  return s;
}

std::vector<Eigen::Vector2d> Inliers(const std::vector<Eigen::Vector2d>& points, const Circle& c, double distance) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    if (std::abs((p - c.centre_m).norm() - c.radius_m) <= distance) out.push_back(p);
  }
  return out;
}

}  // namespace

std::optional<Circle> CircleThrough(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // The centre solves 2 (b - a) . x = |b|^2 - |a|^2 and 2 (c - a) . x = |c|^2 - |a|^2.
  const Eigen::Vector2d ab = b - a, ac = c - a;
  const double det = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  const double scale = ab.squaredNorm() * ac.squaredNorm();
  if (scale <= 0.0 || det * det <= 1e-18 * scale) return std::nullopt;
  const double rb = ab.squaredNorm(), rc = ac.squaredNorm();
  const Eigen::Vector2d offset((ac.y() * rb - ab.y() * rc) / det, (ab.x() * rc - ac.x() * rb) / det);
  Circle out;
  out.centre_m = a + offset;
  out.radius_m = offset.norm();
  return out;
}

Circle RefineCircle(const std::vector<Eigen::Vector2d>& points, const Circle& initial, int iterations) {
  // Minimises sum (|p_i - c| - r)^2 over (cx, cy, r); residual Jacobian row: (-u_i^T, -1), u_i the
  // unit vector from c to p_i.
  Eigen::Vector3d x(initial.centre_m.x(), initial.centre_m.y(), initial.radius_m);
  for (int it = 0; it < iterations && points.size() >= 3; ++it) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const Eigen::Vector2d& p : points) {
      const Eigen::Vector2d d = p - x.head<2>();
      const double n = d.norm();
      if (n < 1e-12) continue;
      const Eigen::Vector3d row(-d.x() / n, -d.y() / n, -1.0);
      const double r = n - x.z();
      jtj += row * row.transpose();
      jtr += row * r;
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    x += step;
    if (step.norm() < 1e-12) break;
  }
  Circle out;
  out.centre_m = x.head<2>();
  out.radius_m = std::abs(x.z());
  return out;
}

std::optional<Circle> FitCircle(const std::vector<Eigen::Vector2d>& points, const CircleFitConfig& config) {
  const size_t n = points.size();
  if (n < 3) return std::nullopt;
  std::optional<Circle> best;
  Score best_score;
  auto consider = [&](size_t i, size_t j, size_t k) {
    const std::optional<Circle> c = CircleThrough(points[i], points[j], points[k]);
    if (!c || c->radius_m > config.max_radius_m) return;
    const Score s = ScoreCircle(points, *c, config.inlier_distance_m);
    if (!best || s.BetterThan(best_score)) {
      best = c;
      best_score = s;
    }
  };
  const double triples = static_cast<double>(n) * static_cast<double>(n - 1) * static_cast<double>(n - 2) / 6.0;
  if (triples <= config.max_hypotheses) {
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        for (size_t k = j + 1; k < n; ++k) consider(i, j, k);
      }
    }
  } else {
    RandomStream rng(config.seed, "circle_fit");
    const int64_t last = static_cast<int64_t>(n) - 1;
    for (int h = 0; h < config.max_hypotheses; ++h) {
      const size_t i = static_cast<size_t>(rng.UniformInt(0, last));
      size_t j = static_cast<size_t>(rng.UniformInt(0, last - 1));
      if (j >= i) ++j;
      size_t k = static_cast<size_t>(rng.UniformInt(0, last - 2));
      for (size_t m : {std::min(i, j), std::max(i, j)}) {
        if (k >= m) ++k;
      }
      consider(i, j, k);
    }
  }
  if (!best) return std::nullopt;

  // Refine on the inliers, then take the refined circle's own inliers (twice: they may change).
  Circle c = *best;
  for (int round = 0; round < 2; ++round) {
    const std::vector<Eigen::Vector2d> in = Inliers(points, c, config.inlier_distance_m);
    if (in.size() < 3) break;
    const Circle refined = RefineCircle(in, c, config.refine_iterations);
    if (!std::isfinite(refined.radius_m) || refined.radius_m > config.max_radius_m) break;
    c = refined;
  }
  const std::vector<Eigen::Vector2d> in = Inliers(points, c, config.inlier_distance_m);
  double sum = 0.0;
  for (const Eigen::Vector2d& p : in) {
    const double r = (p - c.centre_m).norm() - c.radius_m;
    sum += r * r;
  }
  c.inlier_count = static_cast<int>(in.size());
  c.inlier_fraction = static_cast<double>(in.size()) / static_cast<double>(n);
  c.rms_m = in.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(in.size()));
  return c;
}

}  // namespace sws::perception
