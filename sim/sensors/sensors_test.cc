// Proprioceptive and GPS sensor models against ground truth.
#include <gtest/gtest.h>

#include <numbers>

#include "sim/sensors/gps_model.h"
#include "sim/sensors/imu_model.h"
#include "sim/sensors/wheel_encoders.h"
#include "sim/simulation/simulation.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

worlds::World World(const std::string& name) { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath(name)); }

robot::RobotSpec Robot(const std::string& name) { return robot::LoadRobotSpec(robot::RobotSpecPath(name)); }

}  // namespace

TEST(WheelEncoders, QuantizeToFourTicksPerCycleAtTheirRate) {
  robot::EncoderSpec spec;
  spec.counts_per_revolution = 4096;
  spec.rate_hz = 50;
  WheelEncoders enc(spec, 0.0, 0.0);
  const double per_tick = 2 * std::numbers::pi / (4 * 4096);
  auto m = enc.Sample(Time(), 10.5 * per_tick, -2.5 * per_tick);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->left_ticks, 10);
  EXPECT_EQ(m->right_ticks, -3);
  EXPECT_EQ(m->ticks_per_revolution, 16384);
  EXPECT_FALSE(enc.Sample(Time::FromSeconds(0.019), 0, 0)) << "next sample is due at 20 ms";
  EXPECT_TRUE(enc.Sample(Time::FromSeconds(0.020), 0, 0));
}

TEST(WheelEncoders, IntegrateToTheGroundTruthDistanceWithinOnePercentOnFlatStraightDriving) {
  const worlds::World w = World("tiny");
  const robot::RobotSpec chair = Robot("wheelchair");
  const Eigen::Vector2d p = w.LoopPoint(3.0), t = w.LoopTangent(3.0);
  Simulation sim(w, chair, Rigid2d(p, std::atan2(t.y(), t.x())));
  WheelEncoders enc(chair.encoders, sim.LeftWheelAngle(), sim.RightWheelAngle());
  const auto first = enc.Sample(sim.time(), sim.LeftWheelAngle(), sim.RightWheelAngle());
  const Eigen::Vector3d start = sim.MapFromBase().translation();
  msgs::VelocityCommand cmd;
  cmd.linear_mps = 1.0;
  sim.SetCommand(cmd);
  std::optional<msgs::WheelTicks> last;
  double path = 0;
  Eigen::Vector3d prev = start;
  while (sim.time().seconds() < 8.0) {
    sim.Step();
    if (auto m = enc.Sample(sim.time(), sim.LeftWheelAngle(), sim.RightWheelAngle())) last = m;
    const Eigen::Vector3d now = sim.MapFromBase().translation();
    path += (now - prev).norm();
    prev = now;
  }
  ASSERT_TRUE(first && last);
  const double ticks = 0.5 * ((last->left_ticks - first->left_ticks) + (last->right_ticks - first->right_ticks));
  const double odometry = ticks / last->ticks_per_revolution * 2 * std::numbers::pi * chair.base.wheel_radius_m;
  EXPECT_GT(path, 6.5);
  EXPECT_NEAR(odometry, path, 0.01 * path);
}

TEST(ImuModel, GyroShowsItsBiasAndNoiseAtRestAndTheTrueRateInATurn) {
  robot::ImuSpec spec;
  spec.rate_hz = 100;
  spec.gyro_sigma_radps = 0.01;
  spec.gyro_bias_sigma_radps = 0.005;
  spec.gyro_bias_walk_radps_per_sqrt_s = 0.0;
  ImuModel imu(spec, "imu", RandomStream(5, "imu"));
  const Rigid3d pose = Rigid3d::FromRollPitchYaw({0, 0, 0}, 0, 0, 0.7);
  double sum = 0, sum2 = 0;
  const int n = 6000;
  for (int i = 0; i < n; ++i) {
    const auto m = imu.Sample(Time::FromSeconds(i * 0.01), pose, {0, 0, 0.25}, {0, 0, 0});
    ASSERT_TRUE(m);
    const double e = m->angular_velocity_radps.z() - 0.25 - imu.gyro_bias().z();
    sum += e;
    sum2 += e * e;
    // At rest (constant velocity) the accelerometer reads gravity, up in the sensor frame.
    ASSERT_NEAR(m->linear_acceleration_mps2.z(), 9.81, 0.5);
  }
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.001);
  EXPECT_NE(imu.gyro_bias().z(), 0.0);
}

TEST(GpsModel, ErrorIsLargerNearFacadesThanInTheOpenAndTheReceiverUnderstatesIt) {
  const worlds::World w = World("gps_triangle");
  const robot::GpsSpec spec = Robot("trike").gps.at(0);
  // A point 1 m in front of a facade, and a corner of the park far from buildings and trees.
  ASSERT_FALSE(w.buildings.empty());
  const worlds::Building& b = w.buildings.front();
  const Eigen::Vector2d near_facade(b.footprint.center().x(), b.footprint.min().y() - 1.0);
  const Eigen::Vector2d open(-25.0, -25.0);
  ASSERT_TRUE(w.BlockAt(open) && w.blocks[*w.BlockAt(open)].park);
  // RMS of the true error per axis, and of the reported sigma, over an hour of 4 Hz fixes.
  auto measure = [&](const Eigen::Vector2d& xy, double* reported) -> double {
    GpsModel gps(spec, w, RandomStream(11, "gps"));
    double sum2 = 0, rep = 0;
    int n = 0;
    for (double t = 0; t < 3600; t += 0.25) {
      const auto fix = gps.Sample(Time::FromSeconds(t), {xy.x(), xy.y(), 1.0});
      EXPECT_TRUE(fix.has_value());
      if (!fix) return -1;
      sum2 += gps.last_error().squaredNorm() / 2;
      rep += fix->covariance_enu_m2(0, 0);
      ++n;
    }
    *reported = std::sqrt(rep / n);
    return std::sqrt(sum2 / n);
  };
  double rep_near = 0, rep_open = 0;
  const double e_near = measure(near_facade, &rep_near);
  const double e_open = measure(open, &rep_open);
  EXPECT_GT(e_near, 2.0 * e_open) << "near " << e_near << " m, open " << e_open << " m";
  EXPECT_LT(rep_near, 0.7 * e_near) << "optimistic where multipath is worst";
  EXPECT_GT(rep_open, 0.8 * e_open) << "honest in the open";
}

}  // namespace sws::sim
