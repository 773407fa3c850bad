#include "stack/localization/wheel_gyro_odometry.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/random.h"
#include "stack/localization/velocity_motion_model.h"

namespace sws::localization {
namespace {

// A gyro reading of yaw rate w at t, and the encoder counts of wheels turned `left` and `right`
// radians (cpr counts per revolution).
msgs::Imu GyroAt(double t, double w) {
  msgs::Imu imu;
  imu.stamp = Time::FromSeconds(t);
  imu.angular_velocity_radps.z() = w;
  return imu;
}
msgs::WheelTicks TicksAt(double t, double left, double right, double cpr) {
  msgs::WheelTicks ticks;
  ticks.stamp = Time::FromSeconds(t);
  ticks.left_ticks = static_cast<int64_t>(std::floor(left / (2 * M_PI) * cpr));
  ticks.right_ticks = static_cast<int64_t>(std::floor(right / (2 * M_PI) * cpr));
  ticks.ticks_per_revolution = static_cast<int32_t>(cpr);
  return ticks;
}

// The chair stands 3 s, then drives 60 s at 0.8 m/s turning at 0.1 rad/s. Its encoders see the
// wheels' true travel, but its track is 3 % wider than the odometry believes (worn tyres, the
// casters' scrub), and the gyro has a 0.003 rad/s bias and 0.0035 rad/s noise at 100 Hz.
struct Result {
  double heading_error_rad, position_error_m, bias;
};
Result Drive(bool use_gyro) {
  RandomStream random(81, "odometry");
  WheelGyroOdometryConfig config;
  config.use_gyro = use_gyro;
  WheelGyroOdometry odometry(config);
  const double r = config.wheel_radius_m, true_track = config.track_width_m * 1.03, cpr = 16384;
  double left = 0, right = 0;  // wheel angles (rad)
  Rigid2d truth;
  for (int k = 0; k <= 6300; ++k) {  // 100 Hz gyro, 50 Hz encoders
    const double t = k * 0.01;
    const double v = t < 3.0 ? 0.0 : 0.8, w = t < 3.0 ? 0.0 : 0.1;
    if (k > 0) {
      truth = DriveArc(truth, v, w, 0.01);
      left += (v - w * true_track / 2) * 0.01 / r;
      right += (v + w * true_track / 2) * 0.01 / r;
    }
    odometry.AddImu(GyroAt(t, w + 0.003 + random.Normal(0, 0.0035)));
    if (k % 2 == 0) odometry.AddTicks(TicksAt(t, left, right, cpr));
  }
  return {std::abs(WrapAngle(odometry.pose().rotation() - truth.rotation())),
          (odometry.pose().translation() - truth.translation()).norm(), odometry.gyro_bias_radps()};
}

TEST(WheelGyroOdometry, TheGyroHoldsTheHeadingTheEncodersLose) {
  const Result encoders = Drive(false), fused = Drive(true);
  // 6 rad turned with a 3 % track error: the encoders end 0.17 rad off.
  EXPECT_GT(encoders.heading_error_rad, 0.15);
  // The bias is learnt while standing: 2.5 s of readings, sigma 0.0035 / sqrt(250) = 0.00022
  // rad/s. Over 60 s that is 0.013 rad of heading (1 sigma), plus 0.003 rad of integrated noise:
  // within 3 sigma, 0.04 rad, a quarter of the encoders' error.
  EXPECT_NEAR(fused.bias, 0.003, 3 * 0.00022);
  EXPECT_LT(fused.heading_error_rad, 0.04);
  EXPECT_LT(fused.position_error_m, 0.25 * encoders.position_error_m);
}

// Driving straight at 1 m/s, the left wheel spins 0.5 s on a curb lip (its encoder runs 60 %
// fast): the step is flagged, the turn comes from the gyro, and the heading holds.
TEST(WheelGyroOdometry, AWheelSpinningIsFlaggedAndTheGyroHoldsTheHeading) {
  WheelGyroOdometry odometry;
  const double r = 0.17, cpr = 16384;
  double left = 0, right = 0;
  int slipping = 0;
  for (int k = 0; k <= 1000; ++k) {  // 100 Hz gyro, 50 Hz encoders, 10 s
    const double t = k * 0.01;
    const bool spin = t >= 5.0 && t < 5.5;
    const double v = t < 1.0 ? 0.0 : 1.0;
    left += v * (spin ? 1.6 : 1.0) * 0.01 / r;
    right += v * 0.01 / r;
    odometry.AddImu(GyroAt(t, 0.0));  // the chair does not turn
    if (k % 2 == 0) {
      const std::optional<OdometryStep> step = odometry.AddTicks(TicksAt(t, left, right, cpr));
      if (step && step->slipping) {
        ++slipping;
        EXPECT_TRUE(step->gyro);
        EXPECT_GE(t, 5.0);
        EXPECT_LE(t, 5.52);
      }
    }
  }
  EXPECT_GE(slipping, 24);  // the 25 steps of the spin (the first may straddle it)
  // The encoders alone would have turned 0.3 m / 0.56 m = 0.54 rad.
  EXPECT_LT(std::abs(odometry.pose().rotation()), 0.01);
}

TEST(WheelGyroOdometry, TheOtherWheelAndTheGyroBridgeAStuckEncoder) {
  // 20 s straight at 1 m/s, then 10 s turning at 0.2 rad/s; the left encoder stuck from 5 to
  // 10 s and from 22 to 25 s. Without the bridge the odometry loses half of the
  // 8 m driven meanwhile.
  auto drive = [](double stuck_min_m, int64_t* bridged) {
    WheelGyroOdometryConfig config;
    config.stuck_encoder_min_m = stuck_min_m;
    WheelGyroOdometry odometry(config);
    const double r = config.wheel_radius_m, b = config.track_width_m, cpr = 16384;
    double left = 0, right = 0;
    int64_t lost = 0, stuck_at = 0;
    bool was_stuck = false;
    Rigid2d truth;
    for (int k = 0; k <= 3000; ++k) {
      const double t = k * 0.01;
      const double v = t < 1.0 ? 0.0 : 1.0, w = t < 20.0 ? 0.0 : 0.2;
      if (k > 0) {
        truth = DriveArc(truth, v, w, 0.01);
        left += (v - w * b / 2) * 0.01 / r;
        right += (v + w * b / 2) * 0.01 / r;
      }
      odometry.AddImu(GyroAt(t, w));
      if (k % 2 != 0) continue;
      msgs::WheelTicks ticks = TicksAt(t, left, right, cpr);
      const int64_t raw_left = ticks.left_ticks;
      const bool stuck = (t >= 5.0 && t < 10.0) || (t >= 22.0 && t < 25.0);
      if (stuck && !was_stuck) stuck_at = raw_left;
      if (!stuck && was_stuck) lost += raw_left - stuck_at;
      was_stuck = stuck;
      ticks.left_ticks = (stuck ? stuck_at : raw_left) - lost;
      odometry.AddTicks(ticks);
    }
    *bridged = odometry.stuck_encoder_steps();
    return (odometry.pose().translation() - truth.translation()).norm();
  };
  int64_t bridged = 0, off = 0;
  const double with_bridge = drive(0.005, &bridged), without = drive(0.0, &off);
  EXPECT_GT(without, 3.0);
  EXPECT_LT(with_bridge, 0.05);
  EXPECT_GE(bridged, 390);  // of the 400 encoder steps stuck
  EXPECT_EQ(off, 0);
}

}  // namespace
}  // namespace sws::localization

namespace sws::localization {
namespace {

// The chair stands 2 s, speeds up at 0.8 m/s^2 and climbs a 10 % grade at 1 m/s for 60 s; the
// encoders see the distance along the slope, the accelerometer g sin(grade) plus the chair's
// acceleration, with 0.3 m/s^2 of noise at 100 Hz. Returns the odometry's error in the
// horizontal distance (m) and its grade.
std::pair<double, double> ClimbAGrade(const WheelGyroOdometryConfig& config) {
  RandomStream random(5, "grade");
  WheelGyroOdometry odometry(config);
  const double grade = std::atan(0.10), r = config.wheel_radius_m, cpr = 16384;
  double wheel = 0.0, v = 0.0, horizontal = 0.0;
  for (int k = 0; k <= 6200; ++k) {
    const double t = k * 0.01;
    const double a = t < 2.0 || v >= 1.0 ? 0.0 : 0.8;
    if (k > 0) {
      v = std::min(1.0, v + a * 0.01);
      wheel += v * 0.01 / r;
      horizontal += v * 0.01 * std::cos(grade);
    }
    msgs::Imu imu = GyroAt(t, random.Normal(0, 0.0035));
    imu.linear_acceleration_mps2 = {9.80665 * std::sin(grade) + a + random.Normal(0, 0.3), 0.0, 9.80665 * std::cos(grade)};
    odometry.AddImu(imu);
    if (k % 2 == 0) odometry.AddTicks(TicksAt(t, wheel, wheel, cpr));
  }
  return {odometry.pose().translation().x() - horizontal, odometry.grade_sine()};
}

TEST(WheelGyroOdometry, OnAGradeTheDistanceIsTheHorizontalOne) {
  const auto [error, sine] = ClimbAGrade({});
  EXPECT_LT(std::abs(error), 0.03);  // of 60 m (measured: 0.001 m; without the projection 0.29 m)
  EXPECT_NEAR(sine, std::sin(std::atan(0.10)), 0.01);
  WheelGyroOdometryConfig flat;
  flat.grade_time_constant_s = 0.0;
  EXPECT_GT(ClimbAGrade(flat).first, 0.25) << "the slope distance is 0.5 % longer";
}

}  // namespace
}  // namespace sws::localization
