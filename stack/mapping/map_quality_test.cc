#include "stack/mapping/map_quality.h"

#include <gtest/gtest.h>

namespace sws::mapping {
namespace {

// A 400 s lap of a 400 m square (1 m/s, counter-clockwise from (0, 0) heading +x) that ends
// where it starts, and three poles the side lidars saw in its last minute, 3-4 m behind the
// start: two trees, and a parking meter whose signature is its head's (0.12 m, 1.35 m tall).
// Each flag says whether the first 30 s saw that pole again.
MapQualityEvidence ClosingLap(bool tree_a, bool tree_b, bool meter) {
  MapQualityEvidence e;
  for (int t = 0; t <= 400; ++t) {
    const double s = t % 400;
    const int side = static_cast<int>(s / 100);
    const double along = s - 100 * side;
    const Eigen::Vector2d corners[] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
    const Eigen::Vector2d dirs[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    const Eigen::Vector2d xy = corners[side] + dirs[side] * along;
    e.poses.push_back({static_cast<double>(t), Rigid2d(xy, std::atan2(dirs[side].y(), dirs[side].x()))});
  }
  const auto pole = [&](double x, double y, double signature, double height, bool again) {
    MapQualityEvidence::RefinedLandmark l;
    l.position_m = {x, y};
    l.signature_m = signature;
    l.height_m = height;
    l.first_seen_s = again ? 2.0 : 390.0;
    l.last_seen_s = 396.0;
    e.landmarks.push_back(l);
  };
  pole(-3.0, 1.5, 0.18, 1.9, tree_a);
  pole(-4.0, -1.5, 0.15, 1.9, tree_b);
  pole(-3.5, 0.5, 0.12, 1.35, meter);
  return e;
}

TEST(MapQuality, TheLapClosesWhenThePolesBehindItsStartAreSeenAgain) {
  const MapQualityConfig config;
  // Both trees seen again: it closes.
  const MapQuality closed = AssessMapQuality(ClosingLap(true, true, false), config);
  EXPECT_TRUE(closed.closure_checked);
  EXPECT_TRUE(closed.trusted);
  // One tree of two: still half. The meter, which the rear lidar cannot see at the start (its
  // post is 4-5 cm where the rear lidar's plane cuts it), is not asked for: counted, it made this
  // good lap "1 of 3" (new tuning world 17).
  const MapQuality half = AssessMapQuality(ClosingLap(true, false, false), config);
  EXPECT_EQ(half.closure_poles, 2);
  EXPECT_EQ(half.closure_seen, 1);
  EXPECT_TRUE(half.trusted);
  // Neither tree seen again: the start and the end disagree, and the map is not trusted.
  const MapQuality open = AssessMapQuality(ClosingLap(false, false, true), config);
  EXPECT_EQ(open.closure_poles, 2);
  EXPECT_FALSE(open.trusted);
  ASSERT_FALSE(open.warnings.empty());
  EXPECT_NE(open.warnings.back().find("the lap does not close"), std::string::npos) << open.warnings.back();
}

}  // namespace
}  // namespace sws::mapping
