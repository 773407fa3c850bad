#include "stack/perception/sweep_pole_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/random.h"

namespace sws::perception {
namespace {

constexpr double kLidarZ = 0.92;

// What one sweep of the nodding lidar at (0, 0, 0.92) sees of an upright cylinder at (x, y):
// the near half, at 0.25 deg across and 1.5 deg of tilt steps over +-5 deg, 1 cm range noise.
void AddPole(Points3& points, RandomStream& random, double x, double y, double radius) {
  const double range = std::hypot(x, y), bearing = std::atan2(y, x);
  const double half = std::asin(std::min(1.0, radius / range));
  for (double tilt = -0.0873; tilt <= 0.0873; tilt += 0.026) {
    for (double a = bearing - half; a <= bearing + half; a += 0.00436) {
      // The beam's hit on the cylinder (nearest intersection), then noise along the beam.
      const Eigen::Vector2d d(std::cos(a), std::sin(a)), c(x, y);
      const double b = d.dot(c), disc = b * b - (c.squaredNorm() - radius * radius);
      if (disc < 0) continue;
      const double t = b - std::sqrt(disc) + random.Normal(0, 0.01);
      points.emplace_back(t * d.x(), t * d.y(), kLidarZ + t * std::tan(tilt));
    }
  }
}

TEST(SweepPoleSegmentation, FindsPolesOfManyRadiiAtTheirAxis) {
  RandomStream random(71, "sweep");
  Points3 sweep;
  struct Pole {
    double x, y, r;
  };
  const std::vector<Pole> poles = {{3.0, 1.5, 0.04}, {5.0, -2.0, 0.1}, {2.5, -3.5, 0.2}, {-4.0, 4.0, 0.06}, {6.5, 3.0, 0.15}};
  for (const Pole& p : poles) AddPole(sweep, random, p.x, p.y, p.r);
  for (double x = -3; x <= 7; x += 0.02)  // a facade 6 m to the left
    for (double tilt = -0.0873; tilt <= 0.0873; tilt += 0.026)
      sweep.emplace_back(x, 6.0 + random.Normal(0, 0.01), kLidarZ + std::hypot(x, 6.0) * std::tan(tilt));
  AddPole(sweep, random, 9.0, 0.0, 0.1);  // beyond 8 m: not a candidate
  SweepSegmentationStats stats;
  const std::vector<SweepPole> found = SegmentSweepPoles(sweep, {0, 0}, {}, &stats);
  ASSERT_EQ(found.size(), poles.size());
  for (const Pole& p : poles) {
    const SweepPole* match = nullptr;
    for (const SweepPole& f : found)
      if (std::abs(f.z(0) - std::hypot(p.x, p.y)) < 0.1 && std::abs(f.z(1) - std::atan2(p.y, p.x)) < 0.05) match = &f;
    ASSERT_NE(match, nullptr) << p.x << " " << p.y;
    // The axis, not the near surface: range within 3 cm, signature within 30 % + 1 cm.
    EXPECT_NEAR(match->z(0), std::hypot(p.x, p.y), 0.03) << p.x << " " << p.y;
    EXPECT_NEAR(match->z(1), std::atan2(p.y, p.x), 0.01) << p.x << " " << p.y;
    EXPECT_NEAR(match->z(2), p.r, 0.3 * p.r + 0.01) << p.x << " " << p.y;
  }
  EXPECT_EQ(stats.poles, static_cast<int>(poles.size()));
}

}  // namespace
}  // namespace sws::perception
