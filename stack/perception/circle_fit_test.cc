#include "stack/perception/circle_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "stack/common/random.h"

namespace sws::perception {
namespace {

// Points on an arc of a circle (as a lidar sees a pole: the side facing it), with noise.
std::vector<Eigen::Vector2d> Arc(const Eigen::Vector2d& centre, double radius, double from_rad, double to_rad, int n,
                                 double sigma, RandomStream& rng) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    const double a = from_rad + (to_rad - from_rad) * i / (n - 1);
    out.push_back(centre + radius * Eigen::Vector2d(std::cos(a), std::sin(a)) +
                  Eigen::Vector2d(rng.Normal(0, sigma), rng.Normal(0, sigma)));
  }
  return out;
}

TEST(CircleFit, ThroughThreePoints) {
  const auto c = CircleThrough({1, 0}, {0, 1}, {-1, 0});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->centre_m.norm(), 0.0, 1e-15);
  EXPECT_NEAR(c->radius_m, 1.0, 1e-15);
  EXPECT_FALSE(CircleThrough({0, 0}, {1, 1}, {2, 2}));  // collinear
  EXPECT_FALSE(CircleThrough({0, 0}, {0, 0}, {2, 2}));  // repeated
}

TEST(CircleFit, ExactPointsGiveTheExactCircle) {
  RandomStream rng(1, "exact");
  const auto points = Arc({3.0, -1.0}, 0.12, 2.0, 4.0, 6, 0.0, rng);  // 20 triples: every one is tried
  const auto c = FitCircle(points);
  ASSERT_TRUE(c);
  EXPECT_NEAR((c->centre_m - Eigen::Vector2d(3.0, -1.0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(c->radius_m, 0.12, 1e-9);
  EXPECT_EQ(c->inlier_fraction, 1.0);
  EXPECT_LT(c->rms_m, 1e-9);
}

// 144 deg of a 20 cm pole at 4 m, 5 mm noise, 30 % clutter scattered around it: the centre
// within 1.5 cm and the radius within 1.5 cm (about 3 sigma of the noise), over many draws.
TEST(CircleFit, RecoversCentreAndRadiusUnderNoiseAndOutliers) {
  RandomStream rng(7, "noisy");
  const Eigen::Vector2d centre(4.0, 0.5);
  int exhaustive = 0, sampled = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const int n = trial % 2 == 0 ? 8 : 40;  // 56 triples (all tried) or 9880 (200 drawn)
    std::vector<Eigen::Vector2d> points = Arc(centre, 0.2, 0.6 * std::numbers::pi, 1.4 * std::numbers::pi, n, 0.005, rng);
    const int outliers = static_cast<int>(0.3 * n);
    for (int k = 0; k < outliers;) {  // clutter around the pole, off its surface (> 3 inlier distances)
      const Eigen::Vector2d p = centre + Eigen::Vector2d(rng.Uniform(-0.6, 0.2), rng.Uniform(-0.4, 0.4));
      if (std::abs((p - centre).norm() - 0.2) < 0.06) continue;
      points.push_back(p);
      ++k;
    }
    const auto c = FitCircle(points);
    ASSERT_TRUE(c) << trial;
    EXPECT_LT((c->centre_m - centre).norm(), 0.015) << trial;
    EXPECT_NEAR(c->radius_m, 0.2, 0.015) << trial;
    EXPECT_GE(c->inlier_count, n * 9 / 10) << trial;
    EXPECT_LT(c->rms_m, 0.01) << trial;
    (n == 8 ? exhaustive : sampled)++;
  }
  EXPECT_EQ(exhaustive, 25);
  EXPECT_EQ(sampled, 25);
}

TEST(CircleFit, IsDeterministic) {
  RandomStream rng(3, "det");
  std::vector<Eigen::Vector2d> points = Arc({2, 2}, 0.3, 3.0, 5.0, 60, 0.01, rng);
  for (int k = 0; k < 20; ++k) points.push_back({rng.Uniform(1, 3), rng.Uniform(1, 3)});
  const auto a = FitCircle(points), b = FitCircle(points);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->centre_m, b->centre_m);
  EXPECT_EQ(a->radius_m, b->radius_m);
  CircleFitConfig other;
  other.seed = 2;
  const auto c = FitCircle(points, other);  // another seed may pick other triples, same circle
  ASSERT_TRUE(c);
  EXPECT_LT((a->centre_m - c->centre_m).norm(), 0.01);
}

TEST(CircleFit, StraightLinesAndTinySetsGiveNoCircle) {
  std::vector<Eigen::Vector2d> wall;
  for (int i = 0; i < 30; ++i) wall.push_back({5.0, -1.0 + 0.07 * i});
  EXPECT_FALSE(FitCircle(wall));  // collinear: no triple makes a circle below max_radius_m
  EXPECT_FALSE(FitCircle({{0, 0}, {1, 0}}));
}

TEST(CircleFit, RefinementReducesTheResidual) {
  RandomStream rng(5, "refine");
  const auto points = Arc({1, 1}, 0.5, 0.0, 2.0, 30, 0.003, rng);
  Circle rough;
  rough.centre_m = {1.05, 0.96};
  rough.radius_m = 0.45;
  const Circle refined = RefineCircle(points, rough, 10);
  EXPECT_LT((refined.centre_m - Eigen::Vector2d(1, 1)).norm(), 0.005);
  EXPECT_NEAR(refined.radius_m, 0.5, 0.005);
}

}  // namespace
}  // namespace sws::perception
