#include "stack/mapping/fence_rows.h"

#include <gtest/gtest.h>

namespace sws::mapping {
namespace {

Landmark At(double x, double y, double signature) {
  Landmark l;
  l.position_m = {x, y};
  l.signature_m = signature;
  return l;
}

TEST(FenceRows, RemoveRowsOfThinPostsAndMullionsAndKeepSignsMetersAndTrees) {
  LandmarkMap map;
  for (int k = 0; k < 6; ++k) map.push_back(At(10.0 + 2.5 * k, 5.0 + 0.03 * (k % 2), 0.03));  // a fence, 2.5 m posts
  map.push_back(At(0.0, 0.0, 0.03));   // a street sign ...
  map.push_back(At(3.0, 0.5, 0.03));   // ... and another 3 m away: a pair, not a row
  for (int k = 0; k < 5; ++k) map.push_back(At(2.5 * k, -3.0, 0.11));  // meters in a row: thicker
  map.push_back(At(30.0, 0.0, 0.03));  // three thin posts 3 m apart but round a corner: no line
  map.push_back(At(33.0, 0.0, 0.03));
  map.push_back(At(33.0, 3.0, 0.03));
  for (int k = 0; k < 3; ++k) map.push_back(At(50.0 + 1.6 * k, 8.0, 0.065));  // a glass front's mullions
  int removed = 0;
  const LandmarkMap kept = RemoveFenceRows(map, {}, &removed);
  EXPECT_EQ(removed, 9);
  ASSERT_EQ(kept.size(), map.size() - 9);
  for (const Landmark& l : kept) {
    EXPECT_FALSE(l.position_m.y() > 4.9 && l.position_m.x() >= 10.0 && l.position_m.x() < 30.0) << l.position_m.transpose();
    EXPECT_FALSE(l.position_m.x() >= 50.0) << l.position_m.transpose();
  }
  FenceRowConfig off;
  off.enabled = false;
  EXPECT_EQ(RemoveFenceRows(map, off, &removed).size(), map.size());
  EXPECT_EQ(removed, 0);
}

// A post that measured thicker between two thin ones is still in the row (tuning world 20: four
// posts 3 m apart, the third at 0.113 m); a meter or a lamp post beside one sign is no row.
TEST(FenceRows, OnePostMeasuredThickerBetweenThinOnesStaysInTheRow) {
  LandmarkMap map;
  for (int k = 0; k < 4; ++k) map.push_back(At(-85.3 - 3.02 * k, 86.0, k == 2 ? 0.113 : 0.03));
  map.push_back(At(0.0, 0.0, 0.03));  // a sign, a meter and a lamp post in line, 3 m apart
  map.push_back(At(3.0, 0.0, 0.11));
  map.push_back(At(6.0, 0.0, 0.09));
  map.push_back(At(20.0, 0.0, 0.03));  // a meter between two signs, but unevenly: 1.5 and 3.5 m
  map.push_back(At(21.5, 0.0, 0.11));
  map.push_back(At(25.0, 0.0, 0.03));
  int removed = 0;
  const LandmarkMap kept = RemoveFenceRows(map, {}, &removed);
  EXPECT_EQ(removed, 4);
  for (const Landmark& l : kept) EXPECT_LT(l.position_m.y(), 80.0) << l.position_m.transpose();
  FenceRowConfig strict;
  strict.max_member_signature_m = strict.max_signature_m;  // without the rule: the row is broken
  RemoveFenceRows(map, strict, &removed);
  EXPECT_EQ(removed, 0);
}

}  // namespace
}  // namespace sws::mapping
