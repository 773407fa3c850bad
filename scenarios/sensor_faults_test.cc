#include "scenarios/sensor_faults.h"

#include <gtest/gtest.h>

namespace sws::scenarios {
namespace {

const Time kStart = Time::FromNanoseconds(1'000'000'000);
Time At(double s) { return kStart + Duration::Seconds(s); }

TEST(SensorFaults, EachFaultActsOnItsStreamOnlyInsideItsWindow) {
  SensorFaults faults({{"lidar_blackout", 10.0, 20.0, 0.0}, {"gyro_bias", 5.0, 6.0, 0.02}}, kStart);
  msgs::LaserScan scan;
  for (double s : {9.99, 20.0, 30.0}) {
    scan.stamp = At(s);
    EXPECT_TRUE(faults.Keep(scan)) << s;
  }
  for (double s : {10.0, 15.0, 19.99}) {
    scan.stamp = At(s);
    EXPECT_FALSE(faults.Keep(scan)) << s;
  }
  msgs::Imu imu;
  imu.angular_velocity_radps = Eigen::Vector3d(0.1, 0.2, 0.3);
  imu.stamp = At(5.5);
  faults.Apply(imu);
  EXPECT_DOUBLE_EQ(imu.angular_velocity_radps.z(), 0.32);
  EXPECT_DOUBLE_EQ(imu.angular_velocity_radps.x(), 0.1);
  imu.stamp = At(6.0);
  faults.Apply(imu);
  EXPECT_DOUBLE_EQ(imu.angular_velocity_radps.z(), 0.32);  // unchanged outside the window
}

TEST(SensorFaults, AStuckEncoderFreezesAndItsCountsStayLost) {
  SensorFaults faults({{"encoder_stuck", 1.0, 2.0, 0.0}}, kStart);
  std::vector<int64_t> seen;
  for (int k = 0; k <= 30; ++k) {  // 100 counts per 0.1 s on both wheels
    msgs::WheelTicks t;
    t.stamp = At(0.1 * k);
    t.left_ticks = t.right_ticks = 100 * k;
    faults.Apply(t);
    EXPECT_EQ(t.right_ticks, 100 * k);
    seen.push_back(t.left_ticks);
  }
  EXPECT_EQ(seen[9], 900);
  for (int k = 10; k < 20; ++k) EXPECT_EQ(seen[k], 1000) << k;  // stuck at its count at 1 s
  // It counts again from 2 s on, 1000 counts (the window's) short.
  EXPECT_EQ(seen[20], 1000);
  EXPECT_EQ(seen[30], 2000);
}

TEST(SensorFaults, AnEmptyWindowIsAnInputErrorNamingTheFault) {
  try {
    SensorFaults({{"gyro_bias", 0.0, 5.0, 0.01}, {"lidar_blackout", 30.0, 30.0, 0.0}}, kStart);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("faults[1] (lidar_blackout)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sws::scenarios
