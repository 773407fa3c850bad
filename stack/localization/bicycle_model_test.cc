#include "stack/localization/bicycle_model.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <numbers>

#include "stack/common/config.h"

namespace sws::localization {
namespace {

TEST(BicycleModel, StraightDriveWithoutSteeringIgnoresTheEncoderOffset) {
  const BicycleModel model;
  EXPECT_DOUBLE_EQ(model.CentreSpeed(2.0, 0.0), 2.0);
  const BicycleIncrement inc = model.Increment(2.0, 0.0, Duration::Seconds(0.5));
  EXPECT_NEAR(inc.previous_from_current.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(inc.previous_from_current.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(inc.previous_from_current.rotation(), 0.0, 1e-12);
}

TEST(BicycleModel, EncoderOffsetCorrection) {
  // The rear-left encoder runs on the inside of a left turn, slower than the axle centre.
  const BicycleModel model;
  const double steer = 0.3;
  const double vc = model.CentreSpeed(2.0, steer);
  EXPECT_NEAR(vc, 2.0 / (1.0 - std::tan(steer) * 0.76 / 2.83), 1e-12);
  EXPECT_GT(vc, 2.0);
  // The left wheel sits H left of the centre on a circle of radius R = L / tan(steer).
  const double radius = 2.83 / std::tan(steer);
  EXPECT_NEAR(2.0 / vc, (radius - 0.76) / radius, 1e-12);
  EXPECT_NEAR(model.YawRate(2.0, steer), vc / radius, 1e-12);
}

TEST(BicycleModel, ConstantSteerDrivesTheRightCircle) {
  const BicycleModel model;
  const double steer = 0.25, speed = 3.0, dt = 0.025;
  const double radius = 2.83 / std::tan(steer);
  const Eigen::Vector2d centre(0.0, radius);  // left of the start for a left turn
  Rigid2d pose;
  const int steps = 2000;
  for (int i = 0; i < steps; ++i) {
    pose = pose * model.Increment(speed, steer, Duration::Seconds(dt)).previous_from_current;
    ASSERT_NEAR((pose.translation() - centre).norm(), radius, 1e-9) << i;
  }
  // Heading = arc length / radius, and the arc length is the centre speed times the time.
  const double arc = model.CentreSpeed(speed, steer) * dt * steps;
  EXPECT_NEAR(pose.rotation(), WrapAngle(arc / radius), 1e-9);
  // One long step lands where many short ones do: each step is an exact arc.
  const Rigid2d one = model.Increment(speed, steer, Duration::Seconds(dt * 10)).previous_from_current;
  Rigid2d many;
  for (int i = 0; i < 10; ++i) many = many * model.Increment(speed, steer, Duration::Seconds(dt)).previous_from_current;
  EXPECT_NEAR((one.translation() - many.translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(AngleDifference(one.rotation(), many.rotation()), 0.0, 1e-12);
}

TEST(BicycleModel, RightTurnAndReverseAreMirrorImages) {
  const BicycleModel model({.encoder_offset_m = 0.0});
  const Eigen::Vector3d left = model.Delta(2.0, 0.2, 0.1);
  const Eigen::Vector3d right = model.Delta(2.0, -0.2, 0.1);
  EXPECT_NEAR(left.x(), right.x(), 1e-15);
  EXPECT_NEAR(left.y(), -right.y(), 1e-15);
  EXPECT_NEAR(left.z(), -right.z(), 1e-15);
  const Eigen::Vector3d back = model.Delta(-2.0, 0.2, 0.1);
  EXPECT_NEAR(back.x(), -left.x(), 1e-15);
  EXPECT_NEAR(back.y(), left.y(), 1e-15);
  EXPECT_NEAR(back.z(), -left.z(), 1e-15);
}

TEST(BicycleModel, JacobianMatchesNumericalDifferentiation) {
  const BicycleModel model;
  // Straight, tiny turns (the series branch), ordinary and sharp turns, reverse.
  for (const auto& [v, steer, dt] : std::vector<std::tuple<double, double, double>>{
           {2.0, 0.0, 0.025}, {2.0, 1e-7, 0.025}, {0.5, 1e-5, 0.025}, {3.0, 0.3, 0.025},
           {3.0, -0.55, 0.2}, {-1.0, 0.4, 0.1}, {6.0, 0.6, 1.0}}) {
    SCOPED_TRACE(testing::Message() << "v " << v << " steer " << steer << " dt " << dt);
    const Eigen::Matrix<double, 3, 2> j = model.InputJacobian(v, steer, dt);
    const double h = 1e-6;
    const Eigen::Vector3d dv = (model.Delta(v + h, steer, dt) - model.Delta(v - h, steer, dt)) / (2 * h);
    const Eigen::Vector3d ds = (model.Delta(v, steer + h, dt) - model.Delta(v, steer - h, dt)) / (2 * h);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(j(r, 0), dv[r], 1e-7 * (1 + std::abs(dv[r]))) << r;
      EXPECT_NEAR(j(r, 1), ds[r], 1e-7 * (1 + std::abs(ds[r]))) << r;
    }
  }
}

TEST(BicycleModel, CovarianceIsTheInputNoiseThroughTheJacobian) {
  const BicycleModel model({.sigma_speed_mps = 0.1, .sigma_steering_rad = 0.02});
  const BicycleIncrement inc = model.Increment(2.5, 0.2, Duration::Seconds(0.1));
  const Eigen::Matrix<double, 3, 2> j = model.InputJacobian(2.5, 0.2, 0.1);
  const Eigen::Matrix3d expected = j * Eigen::Vector2d(0.01, 0.0004).asDiagonal() * j.transpose();
  EXPECT_LT((inc.covariance - expected).norm(), 1e-15);
  EXPECT_LT((inc.covariance - inc.covariance.transpose()).norm(), 1e-18);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inc.covariance);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-18);
  // Standing still, steering noise moves nothing.
  const BicycleModel steering_noise_only({.sigma_speed_mps = 0.0, .sigma_steering_rad = 0.1});
  EXPECT_EQ(steering_noise_only.Increment(0.0, 0.3, Duration::Seconds(0.1)).covariance.norm(), 0.0);
  // Along-track variance grows as dt^2 for the speed noise.
  const double var1 = model.Increment(2.5, 0.0, Duration::Seconds(0.1)).covariance(0, 0);
  const double var2 = model.Increment(2.5, 0.0, Duration::Seconds(0.2)).covariance(0, 0);
  EXPECT_NEAR(var2 / var1, 4.0, 1e-9);
}

TEST(BicycleModelConfig, LoadsFromYaml) {
  BicycleModelConfig c;
  ConfigReader::Parse("wheelbase_m: 1.2\nencoder_offset_m: 0.3\n", "test.yaml").ReadInto(c);
  EXPECT_EQ(c.wheelbase_m, 1.2);
  EXPECT_EQ(c.encoder_offset_m, 0.3);
  EXPECT_THROW(ConfigReader::Parse("wheel_base_m: 1.2\n", "test.yaml").ReadInto(c), InputError);
}

}  // namespace
}  // namespace sws::localization
