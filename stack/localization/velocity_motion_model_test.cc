#include "stack/localization/velocity_motion_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/angle.h"

namespace sws::localization {
namespace {

TEST(DriveArc, StraightAndQuarterCircle) {
  const Rigid2d straight = DriveArc(Rigid2d(1.0, 2.0, M_PI / 2), 0.5, 0.0, 4.0);
  EXPECT_NEAR(straight.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(straight.translation().y(), 4.0, 1e-12);
  // A quarter circle of radius 2 m to the left, from the origin heading +x, ends at (2, 2).
  const Rigid2d quarter = DriveArc(Rigid2d(), M_PI / 4 * 2.0, M_PI / 4, 2.0);
  EXPECT_NEAR(quarter.translation().x(), 2.0, 1e-12);
  EXPECT_NEAR(quarter.translation().y(), 2.0, 1e-12);
  EXPECT_NEAR(quarter.rotation(), M_PI / 2, 1e-12);
  // Continuous through omega -> 0.
  const Rigid2d almost = DriveArc(Rigid2d(), 1.0, 1e-7, 3.0);
  EXPECT_NEAR(almost.translation().x(), 3.0, 1e-6);
}

// The sampled poses' mean and covariance against the first-order moments: the noise-free arc, and
// J diag(var_v, var_omega) J' with J the arc's Jacobian in (v, omega), for the paper's a1..a4.
TEST(VelocityMotionModel, SampleMomentsMatchTheAnalyticOnes) {
  const VelocityMotionModel model;  // a1..a4 = 0.05, 0.01, 0.001, 0.1
  RandomStream random(51, "motion");
  const Rigid2d start(3.0, -1.0, 0.4);
  const double dt = 0.1;
  for (const auto& [v, w] : {std::pair{1.0, 0.0}, std::pair{0.8, 0.5}, std::pair{0.2, -1.0}}) {
    const Eigen::Vector2d var = model.ControlVariance(v, w, dt);
    EXPECT_NEAR(var(0), 0.05 * v * v + 0.01 * w * w, 1e-15);
    EXPECT_NEAR(var(1), 0.001 * v * v + 0.1 * w * w, 1e-15);
    const auto as_vector = [&](const Rigid2d& p) {
      return Eigen::Vector3d(p.translation().x(), p.translation().y(), start.rotation() + std::remainder(p.rotation() - start.rotation(), 2 * M_PI));
    };
    Eigen::Matrix<double, 3, 2> jac;
    const double h = 1e-6;
    jac.col(0) = (as_vector(DriveArc(start, v + h, w, dt)) - as_vector(DriveArc(start, v - h, w, dt))) / (2 * h);
    jac.col(1) = (as_vector(DriveArc(start, v, w + h, dt)) - as_vector(DriveArc(start, v, w - h, dt))) / (2 * h);
    const Eigen::Matrix3d analytic = jac * var.asDiagonal() * jac.transpose();
    const Eigen::Vector3d expected = as_vector(DriveArc(start, v, w, dt));

    const int n = 200000;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d x = as_vector(model.Sample(start, v, w, dt, random)) - expected;
      sum += x;
      outer += x * x.transpose();
    }
    const Eigen::Vector3d mean = sum / n;
    const Eigen::Matrix3d cov = outer / n - mean * mean.transpose();
    for (int i = 0; i < 3; ++i) {
      // The mean within 4 standard errors; the variances within 2 % (sampling: 0.3 %; the arc's
      // curvature in omega adds a second-order term of its own).
      EXPECT_NEAR(mean(i), 0.0, 4.0 * std::sqrt(analytic(i, i) / n) + 1e-5 * std::sqrt(analytic(i, i))) << v << " " << w << " " << i;
      EXPECT_NEAR(cov(i, i), analytic(i, i), 0.02 * analytic(i, i) + 1e-14) << v << " " << w << " " << i;
    }
  }
}

// With noise_period_s the spread over a stretch of time is the same however often it is predicted:
// ten steps of 0.01 s end as spread out as one of 0.1 s; without it ten steps spread less.
TEST(VelocityMotionModel, NoisePeriodMakesTheSpreadIndependentOfTheStep) {
  const auto spread = [](double period_s, int steps) {
    VelocityMotionModelConfig c;
    c.noise_period_s = period_s;
    const VelocityMotionModel model(c);
    RandomStream random(52, "motion");
    double sum2 = 0.0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      Rigid2d p;
      for (int k = 0; k < steps; ++k) p = model.Sample(p, 1.0, 0.3, 0.1 / steps, random);
      sum2 += WrapAngle(p.rotation() - 0.03) * WrapAngle(p.rotation() - 0.03);
    }
    return std::sqrt(sum2 / n);
  };
  EXPECT_NEAR(spread(0.1, 10) / spread(0.1, 1), 1.0, 0.03);
  EXPECT_NEAR(spread(0.0, 10) / spread(0.0, 1), 1.0 / std::sqrt(10.0), 0.03);
}

}  // namespace
}  // namespace sws::localization
