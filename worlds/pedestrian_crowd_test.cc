// The crowd gives way: a person never walks through a robot in its way, gets past it, walks its
// free path when no robot is near, and the same robot poses give the same positions.
#include "worlds/pedestrian_crowd.h"

#include <gtest/gtest.h>

#include "worlds/world_generator.h"

namespace sws::worlds {
namespace {

World Lehigh() { return GenerateWorld(LoadWorldSpec(std::string(SWS_SOURCE_DIR) + "/worlds/lehigh_loop.yaml"), 1); }

size_t FirstWalker(const World& w) {
  for (size_t k = 0; k < w.pedestrians.size(); ++k) {
    if (w.pedestrians[k].walking) return k;
  }
  ADD_FAILURE() << "no walking pedestrian";
  return 0;
}

const FootprintDisc kFarAway{{1e6, 1e6}, 0.65};

TEST(PedestrianCrowd, WithNoRobotNearEveryoneWalksTheFreePath) {
  const World w = Lehigh();
  PedestrianCrowd crowd(w);
  for (double t = 0.0; t <= 60.0; t += 0.37) {
    crowd.AdvanceTo(t, [](double) { return kFarAway; });
    for (size_t k = 0; k < w.pedestrians.size(); ++k) {
      ASSERT_LT((crowd.Position(k) - w.pedestrians[k].PositionAt(t)).norm(), 1e-9) << "pedestrian " << k << " at " << t;
      ASSERT_EQ(crowd.WaitedS(k), 0.0);
    }
  }
}

TEST(PedestrianCrowd, APersonStepsAroundARobotStandingInTheWayAndWalksOn) {
  const World w = Lehigh();
  const size_t k = FirstWalker(w);
  const Pedestrian& p = w.pedestrians[k];
  // The robot (a wheelchair's disc, 0.65 m) stands on the person's path 6 s of walking ahead.
  const FootprintDisc robot{p.PositionAt(6.0), 0.65};
  PedestrianCrowd crowd(w);
  double closest = 1e9;
  for (double t = 0.0; t <= 30.0; t += 0.02) {
    crowd.AdvanceTo(t, [&](double) { return robot; });
    closest = std::min(closest, (crowd.Position(k) - robot.center).norm());
  }
  // Never closer than touching plus most of the room it keeps (it reacts within a decision period).
  EXPECT_GT(closest, p.radius_m + robot.radius_m + 0.5 * PedestrianCrowd::kRoomM);
  // It stood still a while to step aside, then walked on past: by 30 s it has walked at least 20 s.
  EXPECT_GT(crowd.WaitedS(k), 0.5);
  EXPECT_LT(crowd.WaitedS(k), 10.0);
  // ... and is back on its path once the robot is far behind.
  EXPECT_LT((crowd.Position(k) - p.PositionAt(30.0 - crowd.WaitedS(k))).norm(), 1e-6);
}

TEST(PedestrianCrowd, TheSameRobotPosesGiveTheSamePositionsHoweverOftenTheyAreRead) {
  const World w = Lehigh();
  const size_t k = FirstWalker(w);
  const Pedestrian& p = w.pedestrians[k];
  // A robot driving towards the person along its path at 1 m/s.
  auto robot_at = [&](double t) { return FootprintDisc{p.PositionAt(20.0 - t * 1.0 / std::abs(p.speed_mps)), 0.65}; };
  PedestrianCrowd fine(w), coarse(w);
  for (int i = 0; i <= 4000; ++i) {
    fine.AdvanceTo(i * 0.004, robot_at);  // the physics step
    if (i % 250 == 0) {
      coarse.AdvanceTo(i * 0.004, robot_at);  // once a second
      for (size_t j = 0; j < w.pedestrians.size(); ++j) ASSERT_EQ(fine.Position(j), coarse.Position(j)) << "at step " << i;
    }
  }
  EXPECT_GT(fine.WaitedS(k), 0.0);
}

}  // namespace
}  // namespace sws::worlds
