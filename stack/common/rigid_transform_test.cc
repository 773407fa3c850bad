#include "stack/common/rigid_transform.h"

#include <gtest/gtest.h>

namespace sws {

TEST(Rigid2d, ComposeAndInverse) {
  const Rigid2d map_from_odom(1.0, 2.0, 0.5);
  const Rigid2d odom_from_base(-3.0, 0.5, 2.9);
  const Rigid2d map_from_base = map_from_odom * odom_from_base;
  const Eigen::Vector2d p_base(0.3, -0.7);
  const Eigen::Vector2d p_map = map_from_base * p_base;
  EXPECT_TRUE((map_from_odom * (odom_from_base * p_base)).isApprox(p_map, 1e-12));
  EXPECT_TRUE((map_from_base.inverse() * p_map).isApprox(p_base, 1e-12));
  const Rigid2d identity = map_from_base * map_from_base.inverse();
  EXPECT_NEAR(identity.translation().norm(), 0.0, 1e-12);
  EXPECT_NEAR(identity.rotation(), 0.0, 1e-12);
  // Rotations stay wrapped.
  EXPECT_LE(map_from_base.rotation(), M_PI);
  EXPECT_GT(map_from_base.rotation(), -M_PI);
}

TEST(Rigid3d, ComposeAndInverse) {
  const Rigid3d a = Rigid3d::FromRollPitchYaw({1, 2, 3}, 0.1, -0.2, 1.3);
  const Rigid3d b = Rigid3d::FromRollPitchYaw({-0.5, 0.2, 0.1}, -0.3, 0.05, -2.0);
  const Eigen::Vector3d p(0.4, -1.0, 2.0);
  EXPECT_TRUE(((a * b) * p).isApprox(a * (b * p), 1e-12));
  EXPECT_TRUE((a.inverse() * (a * p)).isApprox(p, 1e-12));
  EXPECT_NEAR(Rigid3d::FromRollPitchYaw({0, 0, 0}, 0, 0, 0.7).Yaw(), 0.7, 1e-12);
}

// A quarter of the way from yaw 0 at the origin to yaw 1.2 rad at (4, -8, 2): yaw 0.3 at (1, -2, 0.5).
TEST(Rigid3d, InterpolateMovesLinearlyAndTurnsAtAConstantRate) {
  const Rigid3d a = Rigid3d::Identity(), b = Rigid3d::FromRollPitchYaw({4, -8, 2}, 0, 0, 1.2);
  const Rigid3d q = Interpolate(a, b, 0.25);
  EXPECT_TRUE(q.translation().isApprox(Eigen::Vector3d(1, -2, 0.5), 1e-12));
  EXPECT_NEAR(q.Yaw(), 0.3, 1e-12);
  EXPECT_TRUE(Interpolate(a, b, 1.0).translation().isApprox(b.translation(), 1e-12));
  EXPECT_NEAR(Interpolate(a, b, 1.0).Yaw(), 1.2, 1e-12);
}

}  // namespace sws
