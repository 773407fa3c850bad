#include "stack/perception/ground_removal.h"

#include <gtest/gtest.h>

#include "stack/common/random.h"

namespace sws::perception {
namespace {

TEST(GroundRemoval, FindsAGradedSidewalkAndKeepsWhatStandsOnIt) {
  RandomStream random(3, "ground");
  const double grade = 0.085;  // the paper's hills
  Points3 points;
  for (int i = 0; i < 3000; ++i) {
    const double x = random.Uniform(-2, 2), y = random.Uniform(0, 3);
    points.emplace_back(x, y, grade * x + random.Normal(0, 0.01));
  }
  const int ground = static_cast<int>(points.size());
  for (int i = 0; i < 400; ++i) {  // a pole at (0.5, 1.5) from 0.1 m to 2 m up the slope
    const double a = random.Uniform(0, 2 * M_PI), z = random.Uniform(0.1, 2.0);
    points.emplace_back(0.5 + 0.05 * std::cos(a), 1.5 + 0.05 * std::sin(a), grade * 0.5 + z);
  }
  for (int i = 0; i < 300; ++i) {  // the street 15 cm below the curb
    const double x = random.Uniform(-2, 2);
    points.emplace_back(x, random.Uniform(-1.5, -0.1), grade * x - 0.15);
  }
  GroundRemovalConfig config;
  std::optional<GroundPlane> plane;
  const Points3 kept = RemoveGround(points, config, &plane);
  ASSERT_TRUE(plane.has_value());
  const Eigen::Vector3d expected = Eigen::Vector3d(-grade, 0, 1).normalized();
  EXPECT_LT(std::acos(plane->normal.dot(expected)), 0.01);
  EXPECT_GE(plane->inliers, ground * 9 / 10);
  // The pole stays (all but its lowest few cm), the sidewalk and the street go.
  EXPECT_GE(kept.size(), 380u);
  EXPECT_LE(kept.size(), 400u);
  for (const Eigen::Vector3f& p : kept) EXPECT_NEAR(p.x(), 0.5, 0.06);
  // Same points, same plane.
  std::optional<GroundPlane> again;
  RemoveGround(points, config, &again);
  EXPECT_EQ(again->normal, plane->normal);
}

TEST(GroundRemoval, NoPlaneKeepsEverything) {
  const Points3 wall = {{0, 0, 0}, {0, 0, 1}, {0, 0.01f, 2}, {0, 0.02f, 0.5f}};  // vertical: no ground
  GroundRemovalConfig config;
  EXPECT_FALSE(FitGroundPlane(wall, config).has_value());
  EXPECT_EQ(RemoveGround(wall, config).size(), wall.size());
  EXPECT_FALSE(FitGroundPlane({}, config).has_value());
}

}  // namespace
}  // namespace sws::perception
