#include "stack/localization/ekf_localization.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/random.h"

namespace sws::localization {
namespace {

// A 120 s circle of 3 m radius among eight landmarks with known ids; odometry with a 2 cm/s and
// 0.02 rad/s noise; sightings in a 60 degree view up to 5 m with 5 cm and 0.02 rad noise. The EKF
// starts 0.3 m off and ends within 5 cm of the truth, its error inside its 5-sigma ellipse throughout.
TEST(EkfLocalization, TracksACircleWithKnownIds) {
  std::vector<MapLandmark> map;
  for (int i = 0; i < 8; ++i) {
    MapLandmark l;
    l.id = 20 + i;
    l.mean = Eigen::Vector3d(4.5 * std::cos(i * M_PI / 4), 4.5 * std::sin(i * M_PI / 4), 0.0);
    map.push_back(l);
  }
  VelocityMotionModelConfig motion{0.01, 0.001, 0.001, 0.01, 0.0, 0.0};
  EkfLocalization ekf(map, motion, 0.05, 0.02);
  Rigid2d truth(3.0, 0.0, M_PI / 2);
  ekf.Initialize(truth * Rigid2d(0.2, -0.2, 0.05), Eigen::Vector3d(0.1, 0.1, 0.01).asDiagonal());
  RandomStream noise(3, "ekf_test");
  const double dt = 0.05, v = 0.3, w = 0.1;
  double error = 0.0;
  bool consistent = true;
  for (int k = 0; k < 2400; ++k) {
    truth = DriveArc(truth, v, w, dt);
    ekf.Predict(v + noise.Normal(0, 0.02), w + noise.Normal(0, 0.02), dt);
    if (k % 4) continue;
    std::vector<PoleMeasurement> z;
    std::vector<int> ids;
    for (const MapLandmark& l : map) {
      const PredictedPole p = PredictPole(truth, l.mean);
      if (p.z(0) > 5.0 || std::abs(p.z(1)) > 0.52) continue;
      z.push_back(p.z + PoleMeasurement(noise.Normal(0, 0.05), noise.Normal(0, 0.02), 0.0));
      ids.push_back(l.id);
    }
    z.push_back({2.0, 0.1, 0.0});  // another robot: its id is no landmark's
    ids.push_back(3);
    EXPECT_EQ(ekf.Update(z, Rigid2d(), ids), static_cast<int>(z.size()) - 1);
    const Eigen::Vector2d e = ekf.pose().translation() - truth.translation();
    error = e.norm();
    if (k > 400) consistent = consistent && e.dot(ekf.covariance().topLeftCorner<2, 2>().inverse() * e) < 25.0;
  }
  EXPECT_LT(error, 0.05);
  EXPECT_TRUE(consistent);
}

}  // namespace
}  // namespace sws::localization
