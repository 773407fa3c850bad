#include "stack/mapping/landmark_map_v1.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include "stack/common/random.h"
#include "stack/mapping/anchors_file.h"
#include "stack/mapping/map_refinement.h"

namespace sws::mapping {
namespace {

// Eq. 13 against Monte Carlo: sample the pose (x, y, theta) and the lidar's (rho, phi), push each
// sample through Eq. 9, and compare the sample covariance with H_t S_t H_t' + H_Q Q H_Q'.
TEST(LandmarkMapV1, Equation13MatchesMonteCarlo) {
  RandomStream random(21, "eq13");
  const Rigid2d pose(10.0, -4.0, 0.7);
  Eigen::Matrix3d pose_cov;
  pose_cov << 0.04, 0.01, 0.002, 0.01, 0.09, -0.001, 0.002, -0.001, 0.0004;
  const double rho = 3.5, phi = -1.2;
  const Eigen::Matrix2d q = Eigen::Vector2d(0.03 * 0.03, 0.01 * 0.01).asDiagonal();
  const LandmarkEstimate e = LandmarkFromRangeBearing(pose, pose_cov, rho, phi, q);

  const Eigen::Matrix3d l = pose_cov.llt().matrixL();
  const int n = 200000;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d d = l * Eigen::Vector3d(random.Normal(0, 1), random.Normal(0, 1), random.Normal(0, 1));
    const double r = rho + random.Normal(0, 0.03), b = phi + random.Normal(0, 0.01);
    const double theta = pose.rotation() + d(2);
    const Eigen::Vector2d m = pose.translation() + d.head<2>() + r * Eigen::Vector2d(std::cos(b + theta), std::sin(b + theta));
    mean += m;
    second += m * m.transpose();
  }
  mean /= n;
  const Eigen::Matrix2d cov = second / n - mean * mean.transpose();
  EXPECT_LT((mean - e.mean).norm(), 0.005);
  // Linearisation and sampling error: within 5 % of the largest entry.
  EXPECT_LT((cov - e.covariance).cwiseAbs().maxCoeff(), 0.05 * e.covariance.cwiseAbs().maxCoeff())
      << "Monte Carlo\n" << cov << "\nEq. 13\n" << e.covariance;
}

TEST(LandmarkMapV1, MergesSightingsOfOnePoleAndKeepsNeighboursApart) {
  std::vector<LandmarkCandidate> candidates;
  auto add = [&](double x, double y, double t, double signature = 0.1) {
    LandmarkCandidate c;
    c.centroid_m = {x, y, 0.8};
    c.signature_m = signature;
    c.pose.stamp = Time::FromSeconds(t);
    c.pose.state << 0, 0, 0, 0, 0;
    c.pose.covariance = TrikePoseEkf::Covariance::Identity() * 0.01;
    c.sensor_xy = {0, 0};
    c.sensor = "lidar_left";
    c.window = c.first_window = c.last_window = static_cast<int>(100 * t);  // one pass each
    candidates.push_back(c);
  };
  add(3.0, 1.0, 1.0);
  add(3.1, 1.05, 2.0);  // the same pole from the other lidar or the next pass
  add(6.0, 1.0, 3.0);   // another pole 3 m on
  add(3.0, 1.45, 4.0, 0.03);  // a street sign 0.45 m from the first pole: its own landmark
  LandmarkMapV1Config config;
  config.correct_half_view_centroid = false;
  const LandmarkMap map = BuildLandmarkMapV1(candidates, config);
  ASSERT_EQ(map.size(), 3u);
  EXPECT_NEAR(map[2].signature_m, 0.03, 1e-9);
  EXPECT_NEAR(map[2].position_m.y(), 1.45, 1e-6);
  EXPECT_EQ(map[0].observations, 2);
  EXPECT_NEAR(map[0].position_m.x(), 3.05, 0.03);
  EXPECT_EQ(map[1].observations, 1);
  // Fusing two sightings shrinks the covariance.
  EXPECT_LT(map[0].covariance_m2.trace(), map[1].covariance_m2.trace());
}

// A parking meter (its head as wide as a lamp post) 0.45 m from a lamp post: one lidar saw them
// apart in the windows 261-262 and 262-263, so they are two landmarks. The same two candidates
// from windows that share no scan (the loop's two ends) are one pole seen twice.
TEST(LandmarkMapV1, KeepsApartTwoPolesOneLidarSawApartInOneWindow) {
  const auto candidate = [](double x, int first_window, int last_window) {
    LandmarkCandidate c;
    c.centroid_m = {x, 2.0, 0.8};
    c.signature_m = 0.105;
    c.pose.state << 0, 0, 0, 0, 0;
    c.pose.covariance = TrikePoseEkf::Covariance::Identity() * 0.01;
    c.sensor = "lidar_right";
    c.window = c.first_window = first_window;
    c.last_window = last_window;
    return c;
  };
  LandmarkMapV1Config config;
  config.correct_half_view_centroid = false;
  const LandmarkMap apart = BuildLandmarkMapV1({candidate(10.0, 261, 262), candidate(10.45, 262, 263)}, config);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_NEAR(apart[0].position_m.x(), 10.0, 1e-6);
  EXPECT_NEAR(apart[1].position_m.x(), 10.45, 1e-6);
  EXPECT_EQ(BuildLandmarkMapV1({candidate(10.0, 261, 262), candidate(10.2, 900, 901)}, config).size(), 1u);
}

TEST(LandmarkMapV1, HalfViewCorrectionMovesTheCentroidToTheAxis) {
  LandmarkCandidate c;
  c.centroid_m = {2.0 - 0.2 * M_PI / 4, 0.0, 1.0};  // the near half of a 0.2 m tree at x = 2
  c.signature_m = 0.2;
  c.pose.state << 0, 0, 0, 0, 0;
  c.pose.covariance = TrikePoseEkf::Covariance::Identity() * 1e-4;
  c.sensor_xy = {0, 0};
  const LandmarkMap map = BuildLandmarkMapV1({c}, {});
  ASSERT_EQ(map.size(), 1u);
  EXPECT_NEAR(map[0].position_m.x(), 2.0, 1e-9);
}

TEST(TagAnchors, PicksTheCandidateWhoseOffsetNeighboursShare) {
  // v1 is shifted by (1.5, -1.0) (a GPS error); each anchor also has a decoy pole nearer to it,
  // at an offset that differs from corner to corner as neighbouring poles do.
  const Eigen::Vector2d shift(1.5, -1.0);
  LandmarkMap v1;
  std::vector<Anchor> anchors;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d pole(40.0 * i, 0.0);
    Landmark l;
    l.signature_m = 0.15;  // trees, seen up to the side scans' top
    l.height_m = 1.9;
    l.id = 2 * i;
    l.position_m = pole - shift;
    v1.push_back(l);
    l.id = 2 * i + 1;
    l.position_m = pole + Eigen::Vector2d(std::cos(2.0 * i), std::sin(2.0 * i)) * 0.6;
    v1.push_back(l);
    Anchor a;
    a.position_m = pole;
    a.name = "corner " + std::to_string(i);
    anchors.push_back(a);
  }
  const std::vector<Anchor> tagged = TagAnchors(anchors, v1, {});
  ASSERT_EQ(tagged.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(tagged[i].landmark_id, 2 * i) << tagged[i].name;
}

TEST(TagAnchors, PassOverMetersAndHydrants) {
  // A click 0.45 m from the tree it means, 0.15 m from a parking meter whose head is as wide as
  // the tree: a meter cannot be seen from above, and at 1.35 m it is no tree.
  LandmarkMap v1(2);
  v1[0].id = 0;
  v1[0].position_m = {0.0, 0.0};
  v1[0].signature_m = 0.11;
  v1[0].height_m = 1.35;
  v1[1].id = 1;
  v1[1].position_m = {0.6, 0.0};
  v1[1].signature_m = 0.11;
  v1[1].height_m = 1.9;
  Anchor a;
  a.position_m = {0.15, 0.0};
  const std::vector<Anchor> tagged = TagAnchors({a}, v1, {});
  ASSERT_EQ(tagged.size(), 1u);
  EXPECT_EQ(tagged[0].landmark_id, 1);
}

}  // namespace
}  // namespace sws::mapping

namespace sws::mapping {
namespace {

TEST(SpreadAnchors, KeepsTheFarthestApartFirst) {
  std::vector<Anchor> anchors(5);
  const Eigen::Vector2d at[] = {{0, 0}, {10, 1}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 5; ++i) {
    anchors[static_cast<size_t>(i)].position_m = at[i];
    anchors[static_cast<size_t>(i)].name = std::to_string(i);
  }
  const std::vector<Anchor> two = SpreadAnchors(anchors, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].name, "0");
  EXPECT_EQ(two[1].name, "3");  // the opposite corner
  const std::vector<Anchor> four = SpreadAnchors(anchors, 4);
  ASSERT_EQ(four.size(), 4u);
  for (const Anchor& a : four) EXPECT_NE(a.name, "1");  // the one beside the first is left out
  EXPECT_EQ(SpreadAnchors(anchors, 0).size(), 0u);
  EXPECT_EQ(SpreadAnchors(anchors, 9).size(), 5u);
}

}  // namespace
}  // namespace sws::mapping
