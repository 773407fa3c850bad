#include "sim/driving/route_driver.h"

#include <gtest/gtest.h>

#include "sim/simulation/collision_monitor.h"
#include "sim/simulation/simulation.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

worlds::World World(const std::string& name) { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath(name)); }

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

TEST(RouteDriver, SteersAroundAPoleStandingOnThePath) {
  worlds::World w = World("tiny");
  // A lamp post right on the loop path, 12 m from the start.
  worlds::Pole post;
  post.id = static_cast<int>(w.poles.size());
  post.type = worlds::PoleType::kLampPost;
  post.position = w.LoopPoint(12.0);
  post.radius_m = 0.1;
  post.height_m = 5;
  w.poles.push_back(post);
  const robot::RobotSpec chair = robot::LoadRobotSpec(robot::RobotSpecPath("wheelchair"));
  auto contacts_with_post = [&](const worlds::World* seen) {
    DrivePath path = LoopPath(w, 1, false);
    Simulation sim(w, chair, path.StartPose());
    RouteDriver driver(path, RouteDriverConfig{}, RandomStream(4, "driver"), seen, chair.base.width_m / 2);
    CollisionMonitor monitor(w, chair.base);
    while (driver.progress_m() < 25 && sim.time().seconds() < 60) {
      sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), 0.02));
      for (int i = 0; i < 5; ++i) sim.Step();
      monitor.Check(sim.MapFromBase(), sim.time().seconds());
    }
    int n = 0;
    for (const CollisionEvent& e : monitor.events()) n += e.object.rfind("pole " + std::to_string(post.id), 0) == 0;
    return n;
  };
  EXPECT_EQ(contacts_with_post(nullptr), 1) << "a blind driver runs into it";
  EXPECT_EQ(contacts_with_post(&w), 0) << "a driver who sees it passes it";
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
