#include "sim/driving/route_driver.h"

#include <gtest/gtest.h>

#include "sim/simulation/simulation.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

worlds::World World(const std::string& name) {
  const auto spec = worlds::LoadWorldSpec(std::string(SWS_SOURCE_DIR) + "/worlds/" + name + ".yaml");
  return worlds::GenerateWorld(spec, spec.seed);
}

// Drives `path` to the end; returns the largest distance from the path and the time taken.
std::pair<double, double> DriveToEnd(const worlds::World& w, const std::string& robot, const DrivePath& path,
                                     uint64_t seed) {
  Simulation sim(w, robot::LoadRobotSpec(robot::RobotSpecPath(robot)), path.StartPose());
  RouteDriver driver(path, RouteDriverConfig{}, RandomStream(seed, "driver"));
  const double dt = 0.02;  // 50 Hz control
  const int steps_per_control = static_cast<int>(std::lround(dt / sim.timestep().seconds()));
  double worst = 0;
  while (!driver.done() && sim.time().seconds() < 1000) {
    sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), dt));
    for (int i = 0; i < steps_per_control; ++i) sim.Step();
    if (sim.time().seconds() > 3) worst = std::max(worst, driver.cross_track_m());
  }
  EXPECT_TRUE(driver.done());
  return {worst, sim.time().seconds()};
}

}  // namespace

TEST(RouteDriver, BothRobotsDriveALapOfTheTinyLoopOnTheSidewalk) {
  const worlds::World w = World("tiny");
  for (const char* robot : {"wheelchair", "trike"}) {
    SCOPED_TRACE(robot);
    const auto [worst, seconds] = DriveToEnd(w, robot, LoopPath(w, 1, false), 1);
    // Within the sidewalk: the path runs 1.25 m from the curb of a 2.5 m sidewalk, and corners are
    // cut by at most the look-ahead's chord.
    EXPECT_LT(worst, 0.9);
    // About 1 m/s with slower corners: 230 m in 200 to 330 s.
    EXPECT_GT(seconds, 200);
    EXPECT_LT(seconds, 330);
  }
}

TEST(RouteDriver, ReverseLoopAndDestinationRoutes) {
  const worlds::World w = World("tiny");
  EXPECT_LT(DriveToEnd(w, "wheelchair", LoopPath(w, 1, true), 2).first, 0.9);
  const DrivePath route = DestinationPath(w, "1", "2");
  EXPECT_FALSE(route.closed);
  EXPECT_LT(DriveToEnd(w, "wheelchair", route, 3).first, 0.9);
}

TEST(RouteDriver, UnknownDestinationsAndMissingRoutesAreInputErrors) {
  const worlds::World w = World("tiny");
  EXPECT_THROW(DestinationPath(w, "1", "99"), InputError);
  EXPECT_THROW(DestinationPath(w, "Nowhere", "1"), InputError);
  worlds::World closed = w;
  for (auto& e : closed.route.edges) e.closed = true;
  EXPECT_THROW(DestinationPath(closed, "1", "2"), InputError);
}

}  // namespace sws::sim
