#include "stack/mapping/pose_track.h"

#include <gtest/gtest.h>

namespace sws::mapping {
namespace {

PoseSample Sample(double t, double x, double yaw) {
  PoseSample s;
  s.stamp = Time::FromSeconds(t);
  s.state << x, 0, 0, yaw, 0;
  s.covariance = TrikePoseEkf::Covariance::Identity();
  return s;
}

TEST(PoseTrack, InterpolatesAcrossTheYawWrapAndClamps) {
  const PoseTrack track({Sample(0, 0, 3.1), Sample(1, 1, -3.1)});
  const PoseSample mid = track.At(Time::FromSeconds(0.5));
  EXPECT_NEAR(mid.state(0), 0.5, 1e-12);
  EXPECT_NEAR(std::abs(mid.state(3)), M_PI, 1e-9);  // the short way round, not through 0
  EXPECT_EQ(track.At(Time::FromSeconds(-1)).state(0), 0.0);
  EXPECT_EQ(track.At(Time::FromSeconds(5)).state(0), 1.0);
  EXPECT_NEAR(track.LengthM(), 1.0, 1e-12);
}

TEST(PoseTrack, PitchUpIsNoseUp) {
  PoseSample s = Sample(0, 0, 0);
  s.state(4) = 0.1;  // climbing
  const Eigen::Vector3d ahead = s.MapFromBase() * Eigen::Vector3d(1, 0, 0);
  EXPECT_GT(ahead.z(), 0.09);
}

}  // namespace
}  // namespace sws::mapping
