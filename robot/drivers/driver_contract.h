// The contract every backend's drivers must keep, as GoogleTest checks. A backend's test calls
// CheckDriverContracts with a backend positioned so that driving forward for a few seconds is
// safe; every interface the robot has is exercised. Sim runs this now; replay and hardware
// backends run the same function.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

#include "robot/drivers/robot_backend.h"
#include "robot/robot_spec.h"

namespace sws::robot {

namespace contract_internal {

template <class Message>
std::vector<Message> Drain(MessageSource<Message>* source) {
  std::vector<Message> out;
  while (auto m = source->Next()) out.push_back(*m);
  return out;
}

template <class Message>
void ExpectOrderedInTime(const std::vector<Message>& messages, const std::string& channel) {
  for (size_t i = 1; i < messages.size(); ++i) {
    EXPECT_LE(messages[i - 1].stamp, messages[i].stamp) << channel << " message " << i << " goes back in time";
  }
}

// Messages per second over `seconds`, within 10 % (or one message) of the device's rate.
inline void ExpectRate(size_t count, double rate_hz, double seconds, const std::string& channel) {
  const double expected = rate_hz * seconds;
  EXPECT_NEAR(static_cast<double>(count), expected, std::max(1.5, 0.1 * expected)) << channel;
}

}  // namespace contract_internal

inline void CheckDriverContracts(RobotBackend& backend, const RobotSpec& robot, double seconds = 3.0) {
  using namespace contract_internal;
  SCOPED_TRACE("backend " + backend.name() + ", robot " + robot.name);
  ASSERT_NE(backend.Base(), nullptr);
  // Nothing is readable before time passes; then drive forward slowly.
  msgs::VelocityCommand cmd;
  cmd.linear_mps = 0.5;
  backend.Base()->Send(cmd);
  const Time start = backend.Now();
  backend.AdvanceTo(start + Duration::Seconds(seconds));
  EXPECT_GE(backend.Now(), start + Duration::Seconds(seconds));

  // Lidars: one channel per spec'd lidar, with its beam count, limits and per-beam timing.
  ASSERT_EQ(backend.LaserChannels().size(), robot.lidars.size());
  for (const LidarSpec& spec : robot.lidars) {
    LaserScanner* laser = backend.Laser(spec.name);
    ASSERT_NE(laser, nullptr) << spec.name;
    EXPECT_EQ(laser->channel(), spec.name);
    const auto scans = Drain(laser);
    ExpectRate(scans.size(), spec.rate_hz, seconds, spec.name);
    ExpectOrderedInTime(scans, spec.name);
    int returns = 0;
    for (const msgs::LaserScan& s : scans) {
      ASSERT_EQ(s.size(), static_cast<size_t>(spec.beams)) << spec.name;
      EXPECT_EQ(s.frame_id, spec.name);
      EXPECT_GT(s.time_increment, Duration());
      EXPECT_NEAR(s.angle_increment_rad * (spec.beams - 1), spec.fov_rad, 1e-6);
      EXPECT_LE(s.BeamTime(s.size() - 1) - s.stamp, Duration::Seconds(1.0 / spec.rate_hz));
      for (size_t i = 0; i < s.size(); ++i) {
        if (!s.IsReturn(i)) continue;
        ++returns;
        EXPECT_GE(s.ranges_m[i], spec.range_min_m) << spec.name << " beam " << i;
        EXPECT_LE(s.ranges_m[i], spec.range_max_m) << spec.name << " beam " << i;
      }
    }
    EXPECT_GT(returns, 0) << spec.name << " saw nothing";
    EXPECT_FALSE(laser->Next().has_value()) << "a drained source stays empty until time passes";
  }

  ASSERT_EQ(backend.DepthChannels().size(), robot.tof_cameras.size());
  for (const TofCameraSpec& spec : robot.tof_cameras) {
    DepthCamera* cam = backend.Depth(spec.name);
    ASSERT_NE(cam, nullptr) << spec.name;
    const auto images = Drain(cam);
    ExpectRate(images.size(), spec.rate_hz, seconds, spec.name);
    ExpectOrderedInTime(images, spec.name);
    for (const msgs::DepthImage& img : images) {
      ASSERT_EQ(img.range_m.size(), static_cast<size_t>(spec.width * spec.height));
      for (float r : img.range_m) EXPECT_TRUE(!std::isfinite(r) || (r > 0 && r <= spec.range_max_m));
    }
  }

  // Encoders: counts only grow when driving forward; ticks per revolution is 4 x CPR.
  ASSERT_NE(backend.Encoders(), nullptr);
  const auto ticks = Drain(backend.Encoders());
  ExpectRate(ticks.size(), robot.encoders.rate_hz, seconds, "wheel_ticks");
  ExpectOrderedInTime(ticks, "wheel_ticks");
  for (size_t i = 1; i < ticks.size(); ++i) {
    EXPECT_GE(ticks[i].left_ticks, ticks[i - 1].left_ticks);
    EXPECT_GE(ticks[i].right_ticks, ticks[i - 1].right_ticks);
    EXPECT_EQ(ticks[i].ticks_per_revolution, 4 * robot.encoders.counts_per_revolution);
  }
  ASSERT_FALSE(ticks.empty());
  EXPECT_GT(ticks.back().left_ticks, ticks.front().left_ticks) << "the wheels turned";

  if (!robot.imus.empty()) {
    ASSERT_NE(backend.Imu(), nullptr);
    const auto imu = Drain(backend.Imu());
    ExpectRate(imu.size(), robot.imus[0].rate_hz, seconds, "imu");
    ExpectOrderedInTime(imu, "imu");
    for (const msgs::Imu& m : imu) {
      EXPECT_TRUE(m.angular_velocity_radps.allFinite());
      EXPECT_NEAR(m.linear_acceleration_mps2.norm(), 9.81, 3.0) << "gravity plus modest motion";
      EXPECT_EQ(m.has_orientation, robot.imus[0].reports_orientation);
    }
  } else {
    EXPECT_EQ(backend.Imu(), nullptr);
  }

  if (!robot.gps.empty()) {
    ASSERT_NE(backend.Gps(), nullptr);
    const auto fixes = Drain(backend.Gps());
    ExpectRate(fixes.size(), robot.gps[0].rate_hz, seconds, "gps");
    ExpectOrderedInTime(fixes, "gps");
    for (const msgs::GpsFix& f : fixes) {
      EXPECT_TRUE(std::isfinite(f.latitude_deg) && std::isfinite(f.longitude_deg));
      EXPECT_TRUE(f.covariance_enu_m2.isApprox(f.covariance_enu_m2.transpose()));
      EXPECT_GT(f.covariance_enu_m2.eigenvalues().real().minCoeff(), 0.0) << "covariance is positive definite";
    }
  }

  bool nodding = false;
  for (const LidarSpec& l : robot.lidars) nodding = nodding || l.nodding;
  if (nodding) {
    ASSERT_NE(backend.NoddingServo(), nullptr);
    const auto angles = Drain(backend.NoddingServo());
    ExpectRate(angles.size(), robot.servo.rate_hz, seconds, "servo");
    double lo = 1e9, hi = -1e9;
    for (const msgs::ServoAngle& a : angles) lo = std::min(lo, a.angle_rad), hi = std::max(hi, a.angle_rad);
    EXPECT_NEAR(lo, robot.servo.lower_rad, 0.03) << "the servo nods between its set points";
    EXPECT_NEAR(hi, robot.servo.upper_rad, 0.03);
  } else {
    EXPECT_EQ(backend.NoddingServo(), nullptr);
  }
}

}  // namespace sws::robot
