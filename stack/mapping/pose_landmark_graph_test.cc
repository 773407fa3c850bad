#include "stack/mapping/pose_landmark_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sws::mapping {
namespace {

// A square drive of 4 x 40 m past 24 poles, the shape of a block: noisy odometry, noisy
// body-frame sightings of the poles within 8 m, two anchored poles and a weak position fix.
struct Scene {
  std::vector<Rigid2d> truth_poses;
  std::vector<Eigen::Vector2d> truth_landmarks;
  PoseLandmarkGraph graph;
};

Scene MakeScene(uint64_t seed, double odometry_sigma, double sighting_sigma) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Scene s;
  Rigid2d pose;
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < 40; ++i) {
      s.truth_poses.push_back(pose);
      pose = pose * Rigid2d(1.0, 0.0, i == 39 ? M_PI / 2 : 0.0);
    }
    for (int k = 0; k < 6; ++k)  // poles 2 m to the left of the sidewalk, every 6.5 m
      s.truth_landmarks.push_back(s.truth_poses[static_cast<size_t>(side * 40 + 3 + 6 * k)] * Eigen::Vector2d(0.0, 2.0));
  }
  // Initial guess: dead reckoning from the noisy odometry.
  Rigid2d guess = s.truth_poses.front();
  s.graph.AddPose(guess);
  const Eigen::Matrix3d q = Eigen::Vector3d(odometry_sigma * odometry_sigma, odometry_sigma * odometry_sigma,
                                            std::pow(odometry_sigma / 5, 2)).asDiagonal();
  for (size_t i = 0; i + 1 < s.truth_poses.size(); ++i) {
    const Rigid2d step = s.truth_poses[i].inverse() * s.truth_poses[i + 1];
    const Rigid2d measured(step.translation() + odometry_sigma * Eigen::Vector2d(n(rng), n(rng)),
                           step.rotation() + odometry_sigma / 5 * n(rng));
    guess = guess * measured;
    s.graph.AddPose(guess);
    s.graph.AddOdometry(static_cast<int>(i), static_cast<int>(i + 1), measured, q);
  }
  for (const Eigen::Vector2d& l : s.truth_landmarks) s.graph.AddLandmark(l + Eigen::Vector2d(0.5, -0.5));
  const Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sighting_sigma * sighting_sigma;
  for (size_t i = 0; i < s.truth_poses.size(); ++i)
    for (size_t j = 0; j < s.truth_landmarks.size(); ++j) {
      const Eigen::Vector2d body = s.truth_poses[i].inverse() * s.truth_landmarks[j];
      if (body.norm() < 8.0)
        s.graph.AddObservation(static_cast<int>(i), static_cast<int>(j), body + sighting_sigma * Eigen::Vector2d(n(rng), n(rng)), r);
    }
  s.graph.AddLandmarkPrior(0, s.truth_landmarks[0], Eigen::Matrix2d::Identity() * 1e-4);
  s.graph.AddLandmarkPrior(12, s.truth_landmarks[12], Eigen::Matrix2d::Identity() * 1e-4);
  return s;
}

TEST(PoseLandmarkGraph, RecoversPosesAndLandmarksFromNoisyOdometryAndSightings) {
  Scene s = MakeScene(7, 0.02, 0.03);
  const double before = (s.graph.Landmark(18) - s.truth_landmarks[18]).norm();
  const GraphSolveStats stats = s.graph.Optimize(50);
  EXPECT_TRUE(stats.converged);
  EXPECT_LT(stats.final_cost, stats.initial_cost);
  double worst_landmark = 0, worst_pose = 0;
  for (size_t j = 0; j < s.truth_landmarks.size(); ++j)
    worst_landmark = std::max(worst_landmark, (s.graph.Landmark(static_cast<int>(j)) - s.truth_landmarks[j]).norm());
  for (size_t i = 0; i < s.truth_poses.size(); ++i)
    worst_pose = std::max(worst_pose, (s.graph.Pose(static_cast<int>(i)).translation() - s.truth_poses[i].translation()).norm());
  EXPECT_GT(before, 0.3);  // dead reckoning alone is far off
  EXPECT_LT(worst_landmark, 0.08);
  EXPECT_LT(worst_pose, 0.08);
}

TEST(PoseLandmarkGraph, LandmarkCovariancesAreConsistentWithTheErrors) {
  // Over repeated scenes, the squared Mahalanobis error of a landmark far from the anchors
  // (2 degrees of freedom) averages 2 when the marginal covariance is right.
  double nees = 0.0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    Scene s = MakeScene(100 + static_cast<uint64_t>(t), 0.02, 0.03);
    s.graph.Optimize(50);
    const std::vector<Eigen::Matrix2d> c = s.graph.LandmarkCovariances();
    const Eigen::Vector2d e = s.graph.Landmark(20) - s.truth_landmarks[20];
    nees += e.dot(c[20].inverse() * e);
  }
  nees /= trials;
  EXPECT_GT(nees, 2.0 * 0.6);
  EXPECT_LT(nees, 2.0 * 1.5);
}

TEST(PoseLandmarkGraph, AWrongSightingPullsWithABoundedForce) {
  Scene clean = MakeScene(3, 0.02, 0.03);
  Scene dirty = MakeScene(3, 0.02, 0.03);
  // 20 sightings of landmark 18 placed 1.5 m off, from the poses that really see it.
  for (int i = 110; i < 130; ++i)
    dirty.graph.AddObservation(i, 18, dirty.truth_poses[static_cast<size_t>(i)].inverse() * dirty.truth_landmarks[18] + Eigen::Vector2d(1.5, 0.0),
                               Eigen::Matrix2d::Identity() * 0.03 * 0.03);
  clean.graph.Optimize(50);
  dirty.graph.Optimize(50);
  EXPECT_LT((dirty.graph.Landmark(18) - clean.graph.Landmark(18)).norm(), 0.25);
}

}  // namespace
}  // namespace sws::mapping
