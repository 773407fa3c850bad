#include "robot/backends/sim/sim_backend.h"

#include <gtest/gtest.h>

#include "robot/drivers/driver_contract.h"
#include "worlds/world_generator.h"

namespace sws::robot {
namespace {

worlds::World Tiny() { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath("tiny")); }

Rigid2d Start(const worlds::World& w) {
  const Eigen::Vector2d p = w.LoopPoint(4.0), t = w.LoopTangent(4.0);
  return Rigid2d(p, std::atan2(t.y(), t.x()));
}

}  // namespace

TEST(SimBackend, WheelchairKeepsTheDriverContracts) {
  const worlds::World w = Tiny();
  const RobotSpec chair = LoadRobotSpec(RobotSpecPath("wheelchair"));
  SimBackend backend(w, chair, Start(w), 1);
  CheckDriverContracts(backend, chair);
}

TEST(SimBackend, TrikeKeepsTheDriverContracts) {
  const worlds::World w = Tiny();
  const RobotSpec trike = LoadRobotSpec(RobotSpecPath("trike"));
  SimBackend backend(w, trike, Start(w), 1);
  CheckDriverContracts(backend, trike);
}

TEST(SimBackend, GroundTruthStreamsAt50Hz) {
  const worlds::World w = Tiny();
  SimBackend backend(w, LoadRobotSpec(RobotSpecPath("wheelchair")), Start(w), 1);
  backend.AdvanceTo(Time::FromSeconds(2.0));
  int n = 0;
  while (backend.GroundTruth()->Next()) ++n;
  EXPECT_NEAR(n, 100, 1);
}

}  // namespace sws::robot
