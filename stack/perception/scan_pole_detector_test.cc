#include "stack/perception/scan_pole_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "stack/common/config.h"
#include "stack/common/random.h"

namespace sws::perception {
namespace {

struct Disc {
  Eigen::Vector2d centre;
  double radius;
};
struct Segment {
  Eigen::Vector2d a, b;
};

// A 2D scene ray-cast from the origin: discs (poles) and segments (walls, box sides).
struct Scene {
  std::vector<Disc> discs;
  std::vector<Segment> segments;

  double Cast(const Eigen::Vector2d& dir) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Disc& d : discs) {
      const double b = dir.dot(d.centre);
      const double disc = b * b - (d.centre.squaredNorm() - d.radius * d.radius);
      if (disc >= 0 && b - std::sqrt(disc) > 0) best = std::min(best, b - std::sqrt(disc));
    }
    for (const Segment& s : segments) {
      const Eigen::Vector2d e = s.b - s.a;
      const double den = dir.x() * e.y() - dir.y() * e.x();
      if (std::abs(den) < 1e-12) continue;
      const double t = (s.a.x() * e.y() - s.a.y() * e.x()) / den;  // along the ray
      const double u = (s.a.x() * dir.y() - s.a.y() * dir.x()) / den;  // along the segment
      if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
    }
    return best;
  }

  // A 180 deg, 0.5 deg scan (beam 0 to the right), ranges with Gaussian noise.
  msgs::LaserScan Scan(double sigma_m, uint64_t seed) const {
    RandomStream rng(seed, "scan");
    msgs::LaserScan s;
    s.frame_id = "lidar";
    s.angle_min_rad = -std::numbers::pi / 2;
    s.angle_increment_rad = std::numbers::pi / 360;
    s.range_max_m = 80;
    for (int i = 0; i < 361; ++i) {
      const double a = s.BeamAngle(static_cast<size_t>(i));
      const double r = Cast({std::cos(a), std::sin(a)});
      s.ranges_m.push_back(std::isfinite(r) && r < 80 ? static_cast<float>(r + rng.Normal(0, sigma_m))
                                                      : msgs::LaserScan::kNoReturn);
    }
    return s;
  }
};

Eigen::Vector2d Position(const msgs::PoleDetection& d) {
  return d.range_m * Eigen::Vector2d(std::cos(d.bearing_rad), std::sin(d.bearing_rad));
}

// The detection nearest `where`, if any lies within `within` m.
std::optional<msgs::PoleDetection> Near(const msgs::PoleDetections& found, const Eigen::Vector2d& where, double within) {
  std::optional<msgs::PoleDetection> best;
  for (const msgs::PoleDetection& d : found.detections) {
    if ((Position(d) - where).norm() <= within && (!best || (Position(d) - where).norm() < (Position(*best) - where).norm())) {
      best = d;
    }
  }
  return best;
}

// Trike-like scene: two poles of 15 and 10 cm radius in front of a wall, and a box whose convex
// corner faces the sensor.
Scene TrikeScene() {
  Scene s;
  s.discs = {{{4.0, 0.5}, 0.15}, {{3.0, -1.0}, 0.10}};
  s.segments = {{{6.0, -4.0}, {6.0, 4.0}},    // wall
                {{3.5, 2.0}, {3.5, 3.5}},     // box face seen head-on
                {{3.5, 2.0}, {5.0, 2.0}}};    // box face seen from below: the corner at (3.5, 2)
  return s;
}

TEST(ScanPoleDetector, PaperDefaultsFindPolesAndRejectWallAndCorner) {
  const ScanPoleDetector detector;  // the paper's parameters
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    const msgs::PoleDetections found = detector.Detect(TrikeScene().Scan(0.005, seed));
    EXPECT_EQ(found.frame_id, "lidar");
    ASSERT_EQ(found.detections.size(), 2u);
    const auto a = Near(found, {4.0, 0.5}, 0.05), b = Near(found, {3.0, -1.0}, 0.05);
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a->radius_m, 0.15, 0.03);
    EXPECT_NEAR(b->radius_m, 0.10, 0.03);
    EXPECT_NEAR(a->bearing_rad, std::atan2(0.5, 4.0), 0.01);  // REP-103: left of x positive
    EXPECT_LT(b->bearing_rad, 0.0);
  }
}

TEST(ScanPoleDetector, ClustersSplitAtGapsAndDropSmallOnes) {
  Scene s;
  s.segments = {{{5.0, -1.0}, {5.0, 1.0}}, {{5.0, 1.3}, {5.0, 1.35}}};  // a wall, a 5 cm sliver
  const ScanPoleDetector detector;
  const std::vector<ScanCluster> clusters = detector.Cluster(s.Scan(0.0, 1));
  ASSERT_EQ(clusters.size(), 1u);  // the sliver has fewer than 4 points
  EXPECT_GT(clusters[0].points_m.size(), 40u);
  for (size_t i = 1; i < clusters[0].points_m.size(); ++i) {
    EXPECT_LE((clusters[0].points_m[i] - clusters[0].points_m[i - 1]).norm(), 0.10);
  }
}

TEST(ScanPoleDetector, CarParkPresetFindsThinPoles) {
  Scene s;
  // Real thin poles show up wider than they are (the beam's footprint); here 5 cm radius.
  s.discs = {{{5.0, 0.3}, 0.05}, {{2.0, -1.0}, 0.05}, {{7.5, 2.0}, 0.07}};
  s.segments = {{{20.0, -20.0}, {20.0, 20.0}}};
  const ScanPoleDetector detector(ScanPoleDetectorConfig::CarPark());
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const msgs::PoleDetections found = detector.Detect(s.Scan(0.005, seed));
    EXPECT_EQ(found.detections.size(), 3u);
    for (const Disc& d : s.discs) EXPECT_TRUE(Near(found, d.centre, 0.05)) << d.centre.transpose();
  }
  // The paper's defaults need four points per pole: the 10-14 cm poles at 5 m and more give two
  // or three, so at most the one at 2 m is found.
  const msgs::PoleDetections paper = ScanPoleDetector().Detect(s.Scan(0.005, 1));
  EXPECT_LE(paper.detections.size(), 1u);
  EXPECT_FALSE(Near(paper, {5.0, 0.3}, 0.1));
}

TEST(ScanPoleDetector, CarParkPresetRejectsWallsCornersBoardsAndOccludedEdges) {
  const ScanPoleDetector detector(ScanPoleDetectorConfig::CarPark());
  Scene walls = TrikeScene();
  walls.discs.clear();
  walls.segments.push_back({{8.0, -5.0}, {8.0, -4.0}});
  // Inside (concave) corner: two walls meeting away from the sensor.
  walls.segments.push_back({{7.0, -3.0}, {7.8, -2.4}});
  walls.segments.push_back({{7.8, -2.4}, {7.0, -1.8}});
  for (const msgs::PoleDetection& d : detector.Detect(walls.Scan(0.002, 3)).detections) {
    ADD_FAILURE() << "detection at " << Position(d).transpose() << " radius " << d.radius_m;
  }

  // A thin pole whose edge is hidden by a nearer object is not taken: its centre is unknown.
  Scene occluded;
  occluded.discs = {{{5.0, 0.0}, 0.03}};
  occluded.segments = {{{3.0, 0.02}, {3.0, 1.0}}, {{20.0, -20.0}, {20.0, 20.0}}};
  EXPECT_FALSE(Near(detector.Detect(occluded.Scan(0.0, 1)), {5.0, 0.0}, 0.1));
}

TEST(ScanPoleDetector, StraightSegmentCheckRejectsSmallBoards) {
  Scene board;
  board.segments = {{{2.5, -0.6}, {2.5, -0.5}}, {{20.0, -20.0}, {20.0, 20.0}}};  // a 10 cm board facing the sensor
  ScanPoleDetectorConfig c = ScanPoleDetectorConfig::CarPark();
  EXPECT_EQ(ScanPoleDetector(c).Detect(board.Scan(0.002, 3)).detections.size(), 1u);  // the preset has the check off
  c.line_min_points = 3;
  c.line_min_extent_m = 0.05;
  c.line_max_rms_m = 0.005;
  EXPECT_TRUE(ScanPoleDetector(c).Detect(board.Scan(0.002, 3)).detections.empty());
}

TEST(ScanPoleDetectorConfig, LoadsFromYamlWithNestedCircleConfig) {
  ScanPoleDetectorConfig c;
  ConfigReader::Parse("min_points: 2\ncircle:\n  inlier_distance_m: 0.01\n", "d.yaml").ReadInto(c);
  EXPECT_EQ(c.min_points, 2);
  EXPECT_EQ(c.circle.inlier_distance_m, 0.01);
  EXPECT_EQ(c.max_radius_m, 0.4);  // the paper's default stays
  EXPECT_THROW(ConfigReader::Parse("circle:\n  inlier_m: 0.01\n", "d.yaml").ReadInto(c), InputError);
}

}  // namespace
}  // namespace sws::perception
