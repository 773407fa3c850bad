#include "stack/mapping/trike_pose_ekf.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/random.h"

namespace sws::mapping {
namespace {

using State = TrikePoseEkf::State;

State RandomState(RandomStream& r) {
  State x;
  x << r.Uniform(-50, 50), r.Uniform(-50, 50), r.Uniform(-5, 5), r.Uniform(-M_PI, M_PI), r.Uniform(-0.1, 0.1);
  return x;
}

}  // namespace

TEST(TrikePoseEkf, JacobiansMatchNumericalDifferentiation) {
  RandomStream r(1, "jacobians");
  const double h = 1e-6;
  for (int trial = 0; trial < 200; ++trial) {
    const State x = RandomState(r);
    const double dl = r.Uniform(0.0, 0.5), da = r.Uniform(-0.05, 0.05);
    const TrikePoseEkf::Covariance js = TrikePoseEkf::StateJacobian(x, dl);
    for (int i = 0; i < 5; ++i) {
      State plus = x, minus = x;
      plus(i) += h;
      minus(i) -= h;
      State d = (TrikePoseEkf::Motion(plus, dl, da) - TrikePoseEkf::Motion(minus, dl, da)) / (2 * h);
      d(3) = AngleDifference(TrikePoseEkf::Motion(plus, dl, da)(3), TrikePoseEkf::Motion(minus, dl, da)(3)) / (2 * h);
      EXPECT_TRUE(js.col(i).isApprox(d, 1e-6) || (js.col(i) - d).norm() < 1e-7) << "Eq. 3 column " << i;
    }
    const Eigen::Matrix<double, 5, 2> jm = TrikePoseEkf::InputJacobian(x);
    const State dl_num = (TrikePoseEkf::Motion(x, dl + h, da) - TrikePoseEkf::Motion(x, dl - h, da)) / (2 * h);
    EXPECT_LT((jm.col(0) - dl_num).norm(), 1e-7) << "Eq. 4, dl";
    State da_num = State::Zero();
    da_num(3) = AngleDifference(TrikePoseEkf::Motion(x, dl, da + h)(3), TrikePoseEkf::Motion(x, dl, da - h)(3)) / (2 * h);
    EXPECT_LT((jm.col(1) - da_num).norm(), 1e-7) << "Eq. 4, da";
  }
}

TEST(TrikePoseEkf, TracksASyntheticDriveWithinItsCovariance) {
  // A 1 m/s drive with turns over an 8.5 % grade: true displacements, odometry with the noise
  // the filter assumes, GPS at 4 Hz (1.5 m), attitude at 100 Hz (0.01 rad).
  RandomStream r(2, "drive");
  const TrikePoseEkfConfig config;
  State truth = State::Zero();
  TrikePoseEkf::Covariance p0 = TrikePoseEkf::Covariance::Zero();
  p0.diagonal() << 4, 4, 1, 0.01, 0.001;
  State start = truth;
  start(0) += 1.0;
  start(1) -= 1.0;
  TrikePoseEkf ekf(start, p0, config);
  const double dt = 0.01;
  int inside_3sigma = 0, samples = 0;
  double nees_sum = 0;
  for (int k = 0; k < 60000; ++k) {  // 10 minutes
    const double t = k * dt;
    const double dl = 1.0 * dt;
    const double da = 0.15 * std::sin(t / 9.0) * dt;
    truth = TrikePoseEkf::Motion(truth, dl, da);
    truth(4) = 0.0848 * std::sin(t / 40.0);  // the grade comes and goes
    const double sl = config.linear_sigma_m + config.linear_sigma_per_m * dl;
    const double sa = config.angular_sigma_rad + config.angular_sigma_per_rad * std::abs(da) + config.angular_sigma_per_m * dl;
    ekf.Predict(dl + sl * r.Normal(), da + sa * r.Normal());
    ekf.UpdateAttitude({WrapAngle(truth(3) + 0.01 * r.Normal()), truth(4) + 0.01 * r.Normal()},
                       Eigen::Matrix2d::Identity() * 1e-4);
    if (k % 25 == 0) {
      ekf.UpdateGps(truth.head<2>() + 1.5 * Eigen::Vector2d(r.Normal(), r.Normal()), Eigen::Matrix2d::Identity() * 2.25);
    }
    if (t < 30) continue;  // after convergence
    const Eigen::Vector2d e = ekf.state().head<2>() - truth.head<2>();
    const Eigen::Matrix2d pxy = ekf.covariance().topLeftCorner<2, 2>();
    const double nees = e.dot(pxy.inverse() * e);
    nees_sum += nees;
    inside_3sigma += std::abs(e.x()) < 3 * std::sqrt(pxy(0, 0)) && std::abs(e.y()) < 3 * std::sqrt(pxy(1, 1));
    ++samples;
  }
  // A consistent filter: mean NEES of a 2D error near 2 (errors are correlated in time, so
  // allow a wide band), and the 3-sigma box holds nearly always.
  const double mean_nees = nees_sum / samples;
  EXPECT_GT(mean_nees, 0.5);
  EXPECT_LT(mean_nees, 4.0);
  EXPECT_GT(static_cast<double>(inside_3sigma) / samples, 0.97);
  // Pitch tracks the grade, so z follows the climb.
  EXPECT_NEAR(ekf.state()(4), truth(4), 0.01);
  EXPECT_NEAR(ekf.state()(2), truth(2), 1.0);
}

}  // namespace sws::mapping
