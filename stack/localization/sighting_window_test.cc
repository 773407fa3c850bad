#include "stack/localization/sighting_window.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/random.h"

namespace sws::localization {
namespace {

// Poles along both sides of a 40 m sidewalk, seen from an odometry frame that is 0.3 rad and
// (5, -2) m off the map's, with 3 cm of noise: the fit recovers map_from_odom.
TEST(SightingWindow, RecoversTheOdometryFrameFromNoisySightings) {
  const Rigid2d map_from_odom(5.0, -2.0, 0.3);
  RandomStream noise(7, "sightings");
  SightingWindow window(40.0);
  for (int k = 0; k <= 40; ++k) {
    const Eigen::Vector2d landmark(k, k % 2 == 0 ? 3.0 : -3.0);
    const Eigen::Vector2d seen = map_from_odom.inverse() * landmark + Eigen::Vector2d(noise.Normal(0, 0.03), noise.Normal(0, 0.03));
    window.Add(k, seen, landmark, k, 0.05 * 0.05, 1.0 / (0.03 * 0.03));
  }
  const std::optional<SightingFit> fit = window.Fit(40.0);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->map_from_odom.rotation(), 0.3, 0.003);
  EXPECT_NEAR(fit->map_from_odom.translation().x(), 5.0, 0.03);
  EXPECT_NEAR(fit->map_from_odom.translation().y(), -2.0, 0.03);
  EXPECT_NEAR(fit->rms_m, 0.03 * std::sqrt(2.0), 0.015);
  EXPECT_EQ(fit->sightings, 41);
  EXPECT_EQ(fit->landmarks, 41);
  EXPECT_NEAR(fit->spread_m, 40.0, 1e-9);  // (0, 3) to (40, 3)
  // The sightings' 3 cm over 40 m (0.4 mrad) and the landmarks' 5 cm (0.6 mrad); the error within 3 sigma.
  EXPECT_GT(fit->heading_sigma_rad, 0.0005);
  EXPECT_LT(fit->heading_sigma_rad, 0.001);
  EXPECT_LT(std::abs(fit->map_from_odom.rotation() - 0.3), 3.0 * fit->heading_sigma_rad);
}

TEST(SightingWindow, ForgetsWhatLiesFartherBackThanItsLength) {
  SightingWindow window(10.0);
  for (int k = 0; k <= 30; ++k) window.Add(k, Eigen::Vector2d(k, 1.0), Eigen::Vector2d(k, 1.0), k % 5, 0.01, 1.0);
  EXPECT_EQ(window.size(), 11);  // those at 20..30 m
  const std::optional<SightingFit> fit = window.Fit(30.0);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->sightings, 11);
  EXPECT_EQ(fit->landmarks, 5);
  EXPECT_FALSE(window.Fit(45.0)) << "nothing within 10 m of 45 m";
}

TEST(SightingWindow, OneLandmarkGivesNoFit) {
  SightingWindow window(10.0);
  for (int k = 0; k < 5; ++k) window.Add(k, Eigen::Vector2d(3.0 - k, 2.0), Eigen::Vector2d(3.0, 2.0), 4, 0.01, 1.0);
  EXPECT_FALSE(window.Fit(4.0));
}

}  // namespace
}  // namespace sws::localization
