#include "stack/localization/pole_observation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sws::localization {
namespace {

TEST(PoleObservation, PredictionAndItsJacobian) {
  const Rigid2d sensor(1.0, 2.0, M_PI / 2);  // looking along +y
  const Eigen::Vector3d landmark(0.0, 5.0, 0.1);
  const PredictedPole p = PredictPole(sensor, landmark);
  EXPECT_NEAR(p.z(0), std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(p.z(1), std::atan2(3.0, -1.0) - M_PI / 2, 1e-12);  // to the left of straight ahead
  EXPECT_GT(p.z(1), 0.0);
  EXPECT_DOUBLE_EQ(p.z(2), 0.1);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d step = Eigen::Vector3d::Zero();
    step(k) = 1e-6;
    const Eigen::Vector3d numeric = Innovation(PredictPole(sensor, landmark + step).z, PredictPole(sensor, landmark - step).z) / 2e-6;
    EXPECT_LT((numeric - p.h.col(k)).norm(), 1e-6) << "column " << k;
  }
}

TEST(PoleObservation, BearingDifferencesWrap) {
  const PoleMeasurement a(3.0, M_PI - 0.01, 0.1), b(3.0, -M_PI + 0.01, 0.1);
  EXPECT_NEAR(Innovation(a, b)(1), -0.02, 1e-12);
}

// Eq. 20 by hand: Q_j diagonal with sigmas 0.1 m, 0.02 rad, 0.05 m (landmark covariance zero, so
// Q_j = Q) and an innovation of one sigma in each: d^2 = 3, |2 pi Q| = (2 pi)^3 (0.1 0.02 0.05)^2.
TEST(PoleObservation, Equation20AgainstAHandComputation) {
  const Rigid2d sensor;
  PredictedPole predicted = PredictPole(sensor, Eigen::Vector3d(4.0, 0.0, 0.1));
  const Eigen::Matrix3d q = Eigen::Vector3d(0.01, 0.0004, 0.0025).asDiagonal();
  const PoleMeasurement z = predicted.z + PoleMeasurement(0.1, 0.02, 0.05);
  const PoleLikelihood l = PoleWeight(z, predicted, Eigen::Matrix3d::Zero(), q);
  EXPECT_NEAR(l.mahalanobis2, 3.0, 1e-9);
  const double by_hand = std::exp(-1.5) / (std::pow(2 * M_PI, 1.5) * 0.1 * 0.02 * 0.05);
  EXPECT_NEAR(l.weight / by_hand, 1.0, 1e-9);
  // A landmark covariance widens Q_j by H Sigma H': the same innovation weighs less in distance.
  const PoleLikelihood wide = PoleWeight(z, predicted, Eigen::Matrix3d::Identity() * 0.01, q);
  EXPECT_LT(wide.mahalanobis2, l.mahalanobis2);
  EXPECT_NEAR(wide.innovation_covariance(0, 0), 0.01 + 0.01, 1e-12);  // H row 0 = [1, 0, 0] at bearing 0
}

// The signature term is what makes association signature-aware: a pole 0.3 m from the prediction
// but of the right radius outweighs one at the predicted place with a radius 0.15 m off.
TEST(PoleObservation, SignatureSeparatesNearbyPolesOfDifferentRadius) {
  const Rigid2d sensor;
  const Eigen::Matrix3d q = Eigen::Vector3d(0.05 * 0.05, 0.02 * 0.02, 0.03 * 0.03).asDiagonal();
  const Eigen::Matrix3d sigma = Eigen::Vector3d(0.01, 0.01, 0.0004).asDiagonal();
  const PoleMeasurement z(5.0, 0.0, 0.04);  // a thin sign post straight ahead
  const PoleLikelihood sign = PoleWeight(z, PredictPole(sensor, {5.0, 0.3, 0.04}), sigma, q);
  const PoleLikelihood tree = PoleWeight(z, PredictPole(sensor, {5.0, 0.0, 0.19}), sigma, q);
  EXPECT_GT(sign.weight, 100.0 * tree.weight);
}

// SightedPoint undoes PredictPole: a pole predicted from a sensor pose is put back where it stands.
TEST(PoleObservation, SightedPointInvertsThePrediction) {
  const Rigid2d sensor(3.0, -2.0, 2.5);
  const Eigen::Vector3d pole(-1.5, 4.0, 0.1);
  const Eigen::Vector2d back = SightedPoint(sensor, PredictPole(sensor, pole).z);
  EXPECT_NEAR(back.x(), pole.x(), 1e-12);
  EXPECT_NEAR(back.y(), pole.y(), 1e-12);
}

}  // namespace
}  // namespace sws::localization
