#include "stack/localization/health_window.h"

#include <gtest/gtest.h>

namespace sws::localization {
namespace {

// Two updates: four observations, one associated; landmarks 1, 2 and 3 expected (2 twice), 2 seen.
TEST(HealthWindow, CountsDistinctLandmarksOverTheWindow) {
  HealthWindow w(5);
  w.Add({3, 1, {1, 2}, {2}, 1.5});
  w.Add({1, 0, {2, 3}, {}, 0.0});
  const HealthWindow::Summary s = w.Summarize();
  EXPECT_EQ(s.observations, 4);
  EXPECT_EQ(s.expected, 3);
  EXPECT_DOUBLE_EQ(s.associated_fraction, 0.25);
  EXPECT_DOUBLE_EQ(s.seen_fraction, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.mean_nis, 1.5);
}

TEST(HealthWindow, ForgetsUpdatesOlderThanItsLength) {
  HealthWindow w(2);
  w.Add({4, 4, {7}, {7}, 4.0});  // forgotten by the third
  w.Add({2, 0, {8}, {}, 0.0});
  w.Add({2, 0, {8}, {}, 0.0});
  const HealthWindow::Summary s = w.Summarize();
  EXPECT_EQ(s.observations, 4);
  EXPECT_DOUBLE_EQ(s.associated_fraction, 0.0);
  EXPECT_DOUBLE_EQ(s.seen_fraction, 0.0);
  EXPECT_EQ(s.expected, 1);
  w.Clear();
  EXPECT_EQ(w.Summarize().observations, 0);
}

TEST(HealthWindow, LostNeedsBothTheObservationsUnexplainedAndTheMapUnseen) {
  HealthWindow clutter(20), occluded(20), lost(20);
  for (int k = 0; k < 10; ++k) {
    clutter.Add({3, 1, {5, 6}, {5, 6}, 1.0});  // people at a crossing: most unexplained, the map's poles seen
    occluded.Add({1, 1, {5, 6, 7}, {5}, 1.0});  // a truck hides two of three poles: what is seen is explained
    lost.Add({2, 0, {5, 6}, {}, 0.0});
  }
  const auto is_lost = [](const HealthWindow& w) { return w.Summarize().lost(10, 0.3, 2, 0.3); };
  EXPECT_FALSE(is_lost(clutter));
  EXPECT_FALSE(is_lost(occluded));
  EXPECT_TRUE(is_lost(lost));
  HealthWindow one_pole(20);
  for (int k = 0; k < 10; ++k) one_pole.Add({2, 0, {5}, {}, 0.0});
  EXPECT_FALSE(is_lost(one_pole)) << "one landmark expected is not enough to call the chair lost";
}

}  // namespace
}  // namespace sws::localization
