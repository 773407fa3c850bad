#include "robot/robot_spec.h"

#include <gtest/gtest.h>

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

}  // namespace sws::robot
