#include "stack/perception/ground_plane_tracking.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stack/common/random.h"

namespace sws::perception {
namespace {

// What the ToF cameras see ahead of the chair: ground from 0.5 to 5 m ahead, +-2 m across, on a
// plane pitched `pitch` (a grade starting under the chair) and `offset` below the ideal z = 0,
// denser up close as a camera's rays are, with 2 cm noise; and a box 0.6 m wide and 0.8 m tall
// standing 2.5 m ahead.
std::vector<Eigen::Vector3d> Frame(RandomStream& random, double pitch, double offset, bool box = true, bool ground = true) {
  std::vector<Eigen::Vector3d> points;
  if (ground) {
    for (int i = 0; i < 2500; ++i) {
      const double x = 0.5 + 4.5 * std::pow(random.Uniform(), 2.0), y = random.Uniform(-2.0, 2.0);
      points.emplace_back(x, y, x * std::tan(pitch) - offset + random.Normal(0, 0.02));
    }
  }
  if (box) {
    for (int i = 0; i < 600; ++i) {
      const double y = random.Uniform(-0.3, 0.3), z = random.Uniform(0.0, 0.8);
      points.emplace_back(2.5 + random.Normal(0, 0.02), y, 2.5 * std::tan(pitch) - offset + z);
    }
  }
  return points;
}

TEST(GroundPlaneTracking, Equation18WeightsFallWithDistanceAndRiseWithRange) {
  const GroundPlaneTracker tracker(Plane{});
  const GroundPlaneTrackingConfig c;
  // On the plane at x = 2 m (g = 1): (1 - alpha) / (1 + beta e^-delta) + alpha.
  EXPECT_NEAR(tracker.Weight({2.0, 0.0, 0.0}, Plane{}), (1 - c.alpha) / (1 + c.beta * std::exp(-c.delta)) + c.alpha, 1e-12);
  // At delta / gamma = 5 cm off the plane, halfway between 1 and alpha.
  EXPECT_NEAR(tracker.Weight({2.0, 0.0, 0.05}, Plane{}), (1 - c.alpha) / 2 + c.alpha, 1e-12);
  EXPECT_LT(tracker.Weight({2.0, 0.0, 0.3}, Plane{}), 0.011);
  // g: a point 1 m ahead weighs a quarter of one 2 m ahead.
  EXPECT_NEAR(tracker.Weight({1.0, 0.0, 0.0}, Plane{}) / tracker.Weight({2.0, 0.0, 0.0}, Plane{}), 0.25, 1e-12);
}

TEST(GroundPlaneTracking, TracksAGradeAndSeparatesTheObstacle) {
  RandomStream random(91, "tof");
  GroundPlaneTracker tracker(Plane{});
  // The chair rolls onto a 5 % grade over 20 frames (3 s at 7 Hz) and on for 10 more; the ground
  // also sits 3 cm lower than the extrinsics say.
  const double pitch = 0.05, offset = 0.03;
  for (int k = 0; k < 30; ++k) tracker.Update(Frame(random, pitch * std::min(1.0, k / 20.0), offset));
  const Plane& p = tracker.plane();
  const Eigen::Vector3d truth = Eigen::Vector3d(-std::sin(pitch), 0.0, std::cos(pitch));
  EXPECT_LT(std::acos(std::min(1.0, p.normal.dot(truth))), 0.01);  // within 0.6 deg
  EXPECT_NEAR(p.Height({0.0, 0.0, -offset}), 0.0, 0.02);          // the plane passes under the chair
  // The box's points above 5 cm are obstacles; the ground's are not.
  int box = 0;
  for (const Eigen::Vector3d& o : tracker.obstacles()) box += std::abs(o.x() - 2.5) < 0.1;
  EXPECT_GT(box, 500);
  EXPECT_LT(static_cast<int>(tracker.obstacles().size()) - box, 60);  // at most 2.4 % of the ground
}

TEST(GroundPlaneTracking, TheRegularizationHoldsThePlaneWhenOnlyAWallIsInView) {
  RandomStream random(92, "wall");
  GroundPlaneTracker tracker(Plane{});
  tracker.Update(Frame(random, 0.0, 0.0));
  // The camera sees only the box face: a plain fit would tilt onto it.
  for (int k = 0; k < 5; ++k) tracker.Update(Frame(random, 0.0, 0.0, true, false));
  EXPECT_GT(tracker.plane().normal.z(), 0.99);
  EXPECT_NEAR(tracker.plane().Height({1.0, 0.0, 0.0}), 0.0, 0.05);
  GroundPlaneTrackingConfig none;
  none.regularization_points = 0;
  GroundPlaneTracker unregularized(Plane{}, none);
  unregularized.Update(Frame(random, 0.0, 0.0));
  for (int k = 0; k < 5; ++k) unregularized.Update(Frame(random, 0.0, 0.0, true, false));
  EXPECT_LT(unregularized.plane().normal.z(), 0.5) << "without it the plane turns onto the wall: " << unregularized.plane().normal.transpose();
}

}  // namespace
}  // namespace sws::perception
