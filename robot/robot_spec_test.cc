#include "robot/robot_spec.h"
#include "robot/footprint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace sws::robot {

TEST(RobotSpec, ShippedRobotsLoadWithThePapersSensors) {
  const RobotSpec chair = LoadRobotSpec(RobotSpecPath("wheelchair"));
  EXPECT_EQ(chair.base.kinematics, "differential");
  EXPECT_DOUBLE_EQ(chair.base.max_speed_mps, 1.2);
  EXPECT_EQ(chair.encoders.counts_per_revolution, 4096);
  ASSERT_EQ(chair.lidars.size(), 1u);
  EXPECT_EQ(chair.lidars[0].beams, 1081);
  EXPECT_TRUE(chair.lidars[0].nodding);
  ASSERT_EQ(chair.tof_cameras.size(), 2u);
  EXPECT_EQ(chair.tof_cameras[0].width * chair.tof_cameras[0].height, 48 * 60);

  const RobotSpec trike = LoadRobotSpec(RobotSpecPath("trike"));
  EXPECT_EQ(trike.base.kinematics, "tricycle");
  ASSERT_EQ(trike.lidars.size(), 3u);
  for (const LidarSpec& l : trike.lidars) EXPECT_DOUBLE_EQ(l.rate_hz, 75.0);
  ASSERT_EQ(trike.imus.size(), 1u);
  EXPECT_TRUE(trike.imus[0].reports_orientation);
  ASSERT_EQ(trike.gps.size(), 1u);
  EXPECT_DOUBLE_EQ(trike.gps[0].rate_hz, 4.0);
}

TEST(RobotSpec, UnknownRobotAndBadFieldsAreErrors) {
  EXPECT_THROW(RobotSpecPath("hovercraft"), InputError);
  const std::string file = ::testing::TempDir() + "/bad_robot.yaml";
  std::ofstream(file) << "name: x\nbase: {kinematics: tricycle}\n";
  try {
    LoadRobotSpec(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("base.wheelbase_m"), std::string::npos) << e.what();
  }
  std::ofstream(file) << "name: x\nbase: {kinematics: hover}\n";
  EXPECT_THROW(LoadRobotSpec(file), InputError);
}

// The trike's footprint sits half a wheelbase ahead of its rear axle (its base origin); a box
// beside the turned trike touches it only where the rotated rectangle reaches, and a point's
// distance is measured to the rectangle's nearest edge.
TEST(Footprint, TheTrikesRectangleSitsAheadOfItsRearAxle) {
  const RobotSpec trike = LoadRobotSpec(RobotSpecPath("trike"));
  const Footprint f = FootprintOf(trike.base);
  EXPECT_DOUBLE_EQ(f.front_m() - f.rear_m(), trike.base.wheelbase_m);
  EXPECT_DOUBLE_EQ(f.front_m() + f.rear_m(), trike.base.length_m);
  EXPECT_DOUBLE_EQ(2 * f.half_width_m, trike.base.width_m);
  const Footprint square{0.0, 1.0, 1.0};  // 2 x 2 m about the origin
  const Rigid2d turned(0.0, 0.0, M_PI / 4);  // its corners reach sqrt(2) along the axes
  EXPECT_TRUE(square.Overlaps(turned, Eigen::AlignedBox2d(Eigen::Vector2d(1.3, -0.1), Eigen::Vector2d(2.0, 0.1))));
  EXPECT_FALSE(square.Overlaps(turned, Eigen::AlignedBox2d(Eigen::Vector2d(1.3, 1.0), Eigen::Vector2d(2.0, 2.0))));
  EXPECT_FALSE(square.Overlaps(Rigid2d(), Eigen::AlignedBox2d(Eigen::Vector2d(1.3, -0.1), Eigen::Vector2d(2.0, 0.1))));
  EXPECT_NEAR(square.Distance(Rigid2d(), {3.0, 0.0}), 2.0, 1e-12);
  EXPECT_NEAR(square.Distance(Rigid2d(), {0.5, 0.5}), 0.0, 1e-12);
  EXPECT_NEAR(square.Distance(turned, {3.0, 0.0}), 3.0 - std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(square.CircumRadius(), std::sqrt(2.0), 1e-12);
}

}  // namespace sws::robot
