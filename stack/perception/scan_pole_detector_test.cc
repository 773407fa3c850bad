#include "stack/perception/scan_pole_detector.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"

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

  // A 180 deg, 0.5 deg scan (beam 0 to the right), ranges with Gaussian noise. footprint_rad > 0:
  // each beam is a fan of 11 rays over its footprint and returns the first echo (the nearest hit),
  // as a SICK does: every object looks wider by the footprint.
  msgs::LaserScan Scan(double sigma_m, uint64_t seed, double footprint_rad = 0.0) const {
    RandomStream rng(seed, "scan");
    msgs::LaserScan s;
    s.frame_id = "lidar";
    s.angle_min_rad = -std::numbers::pi / 2;
    s.angle_increment_rad = std::numbers::pi / 360;
    s.range_max_m = 80;
    for (int i = 0; i < 361; ++i) {
      const double a = s.BeamAngle(static_cast<size_t>(i));
      double r = std::numeric_limits<double>::infinity();
      for (int k = -5; k <= 5; ++k) {
        const double b = a + footprint_rad * k / 10.0;
        r = std::min(r, Cast({std::cos(b), std::sin(b)}));
      }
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

constexpr double kDeg = std::numbers::pi / 180;

// The Car Park: 3 cm radius poles at 2 to 14 m in front of a wall at 20 m, a car-like box (4.5 x
// 1.8 m) with a corner towards the sensor, a 1 cm wire post, all seen with a 1 deg footprint.
Scene CarParkScene() {
  Scene s;
  s.discs = {{{2.0, -1.2}, 0.03}, {{4.0, 1.0}, 0.03}, {{7.0, -2.0}, 0.03}, {{10.0, 3.0}, 0.03}, {{14.0, -1.0}, 0.03}};
  s.segments = {{{20.0, -30.0}, {20.0, 30.0}},  // wall
                {{5.0, 4.0}, {9.5, 4.0}},       // box: near long side, seen obliquely
                {{5.0, 4.0}, {5.0, 5.8}},       // near short side: the corner at (5, 4) faces the sensor
                {{9.5, 4.0}, {9.5, 5.8}}, {{5.0, 5.8}, {9.5, 5.8}}};
  return s;
}

TEST(ScanPoleDetector, ExpectedPointsScaleWithRange) {
  const ScanPoleDetector detector(ScanPoleDetectorConfig::CarPark());
  const double step = 0.5 * kDeg;
  // (2 atan(R / r) + footprint) / step: 1 deg footprint = 2 beams, plus the pole's own width.
  EXPECT_NEAR(detector.ExpectedPoints(10.0, step), (2 * std::atan(0.003) + kDeg) / step, 1e-12);
  EXPECT_NEAR(detector.ExpectedPoints(1e6, step), 2.0, 1e-3);
  EXPECT_GT(detector.ExpectedPoints(2.0, step), detector.ExpectedPoints(8.0, step));
  EXPECT_EQ(ScanPoleDetector().ExpectedPoints(10.0, step), 0.0);  // the paper's defaults: off
}

TEST(ScanPoleDetector, CarParkPresetFindsThinPolesAndRejectsWallBoxAndWire) {
  Scene s = CarParkScene();
  const ScanPoleDetector detector(ScanPoleDetectorConfig::CarPark());
  const ScanPoleDetector strict(ScanPoleDetectorConfig::CarParkStrict());
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const msgs::LaserScan scan = s.Scan(0.005, seed, kDeg);
    const msgs::PoleDetections found = detector.Detect(scan);
    for (const Disc& disc : s.discs) {
      // The nearest return along the mean bearing: the pole's face, within a few cm.
      const auto hit = Near(found, disc.centre, 0.1);
      ASSERT_TRUE(hit) << disc.centre.transpose();
      EXPECT_NEAR(hit->range_m, disc.centre.norm() - disc.radius, 0.03);
    }
    // Nothing else: not the wall, the box's corner or its ends against the wall.
    EXPECT_EQ(found.detections.size(), s.discs.size());
    // The strict preset wants the full expected count, which a pole gives or misses by one beam
    // depending on where the beams fall on it: a subset of the poles, nothing else.
    const msgs::PoleDetections sure = strict.Detect(scan);
    EXPECT_GE(sure.detections.size(), 3u);
    for (const msgs::PoleDetection& d : sure.detections) {
      bool on_pole = false;
      for (const Disc& disc : s.discs) on_pole = on_pole || (Position(d) - disc.centre).norm() < 0.1;
      EXPECT_TRUE(on_pole) << Position(d).transpose();
    }
  }
  // A 1 cm wire post at 6 m covers 1.19 deg (2 beams here; 3 in 38 % of placements) where a 3 cm
  // pole covers 1.57 deg (3 or 4 beams, 3 needed): rejected, while a pole in the same place is taken.
  Scene wire = s;
  wire.discs = {{{6.0, -0.5}, 0.01}};
  Scene pole = s;
  pole.discs = {{{6.0, -0.5}, 0.03}};
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_FALSE(Near(detector.Detect(wire.Scan(0.005, seed, kDeg)), {6.0, -0.5}, 0.1));
    EXPECT_TRUE(Near(detector.Detect(pole.Scan(0.005, seed, kDeg)), {6.0, -0.5}, 0.1));
  }
  // The paper's defaults need four points per pole: the poles beyond 4 m give fewer.
  const msgs::PoleDetections paper = ScanPoleDetector().Detect(s.Scan(0.005, 1, kDeg));
  EXPECT_FALSE(Near(paper, {10.0, 3.0}, 0.1));
  EXPECT_FALSE(Near(paper, {14.0, -1.0}, 0.1));
}

// A scan of `scene` with the returns of the beams in [first, last] removed (a thin pole drops
// beams from scan to scan).
msgs::LaserScan WithDropouts(const Scene& scene, uint64_t seed, int first, int last) {
  msgs::LaserScan scan = scene.Scan(0.003, seed, kDeg);
  for (int i = first; i <= last; ++i) scan.ranges_m[static_cast<size_t>(i)] = msgs::LaserScan::kNoReturn;
  return scan;
}

TEST(ScanPoleConfirmer, TakesWeakCandidatesNearRecentStrongOnesOnly) {
  Scene s;
  s.discs = {{{8.0, 0.0}, 0.03}};
  s.segments = {{{20.0, -30.0}, {20.0, 30.0}}};
  const msgs::LaserScan full = s.Scan(0.003, 1, kDeg);
  std::vector<int> beams;
  for (int i = 0; i < static_cast<int>(full.size()); ++i) {
    if (full.ranges_m[static_cast<size_t>(i)] < 10) beams.push_back(i);
  }
  ASSERT_GE(beams.size(), 3u);
  // Keep one return of the pole: too few points for a strong detection.
  const msgs::LaserScan weak = WithDropouts(s, 2, beams.front(), beams.back() - 1);
  const ScanPoleDetector detector(ScanPoleDetectorConfig::CarPark());
  ASSERT_TRUE(Near(detector.Detect(full), {8.0, 0.0}, 0.1));
  ASSERT_FALSE(Near(detector.Detect(weak), {8.0, 0.0}, 0.1));

  ScanPoleConfirmerConfig config = ScanPoleConfirmerConfig::CarPark();
  {
    ScanPoleConfirmer confirmer(config);  // no history: the weak candidate stays out
    EXPECT_TRUE(confirmer.Update(weak, Rigid2d()).detections.empty());
  }
  {
    // The sensor moved 0.5 m forward between the scans: in the odometry frame the pole stays put.
    Scene moved = s;
    moved.discs[0].centre.x() -= 0.5;
    moved.segments[0] = {{19.5, -30.0}, {19.5, 30.0}};
    const msgs::LaserScan moved_clean = moved.Scan(0.0, 1, kDeg);
    std::vector<int> moved_beams;
    for (int i = 0; i < static_cast<int>(moved_clean.size()); ++i) {
      if (moved_clean.ranges_m[static_cast<size_t>(i)] < 10) moved_beams.push_back(i);
    }
    const msgs::LaserScan one_left = WithDropouts(moved, 3, moved_beams.front(), moved_beams.back() - 1);
    ScanPoleConfirmer confirmer(config);
    EXPECT_EQ(confirmer.Update(full, Rigid2d()).detections.size(), 1u);
    const msgs::PoleDetections confirmed = confirmer.Update(one_left, Rigid2d(Eigen::Vector2d(0.5, 0.0), 0.0));
    EXPECT_TRUE(Near(confirmed, {7.5, 0.0}, 0.1));
    // With a wrong pose (2 m off) nothing confirms it.
    ScanPoleConfirmer wrong(config);
    wrong.Update(full, Rigid2d());
    EXPECT_TRUE(wrong.Update(one_left, Rigid2d(Eigen::Vector2d(2.5, 0.0), 0.0)).detections.empty());
    // History runs out after history_scans scans without a strong detection.
    ScanPoleConfirmer forgetful(config);
    forgetful.Update(full, Rigid2d());
    for (int k = 0; k < config.history_scans; ++k) forgetful.Update(one_left, Rigid2d(Eigen::Vector2d(0.5, 0.0), 0.0));
    EXPECT_TRUE(forgetful.Update(one_left, Rigid2d(Eigen::Vector2d(0.5, 0.0), 0.0)).detections.empty());
  }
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
