#include "sim/driving/route_driver.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

// The tiny world with a lamp post (r 0.1 m) on its loop path `s_m` from the start; *id is its id.
worlds::World TinyWithAPostOnThePath(double s_m, int* id) {
  worlds::World w = World("tiny");
  worlds::Pole post;
  post.id = *id = static_cast<int>(w.poles.size());
  post.type = worlds::PoleType::kLampPost;
  post.position = w.LoopPoint(s_m);
  post.radius_m = 0.1;
  post.height_m = 5;
  w.poles.push_back(post);
  return w;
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

// The mapping trike's lap goes on past its start (DrivePath::overlap_m), so that it sees the
// poles of its first metres again; it stops that far along the loop's second lap.
TEST(RouteDriver, ALoopWithAnOverlapEndsThatFarPastItsStart) {
  const worlds::World w = World("tiny");
  DrivePath path = LoopPath(w, 1, false);
  path.overlap_m = 15.0;
  Simulation sim(w, robot::LoadRobotSpec(robot::RobotSpecPath("trike")), path.StartPose());
  RouteDriver driver(path, RouteDriverConfig{}, RandomStream(4, "driver"));
  const double dt = 0.02;
  const int steps_per_control = static_cast<int>(std::lround(dt / sim.timestep().seconds()));
  while (!driver.done() && sim.time().seconds() < 1000) {
    sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), dt));
    for (int i = 0; i < steps_per_control; ++i) sim.Step();
  }
  ASSERT_TRUE(driver.done());
  EXPECT_NEAR(driver.progress_m(), path.Length() + 15.0, 0.5);
  // Where it stands: 15 m along the loop from the start (within the cross-track and the stop).
  EXPECT_LT((sim.MapFromBase().translation().head<2>() - path.PointAt(15.0)).norm(), 1.5);
}

TEST(RouteDriver, SteersAroundAPoleStandingOnThePath) {
  // A lamp post right on the loop path, 12 m from the start.
  int post_id = 0;
  const worlds::World w = TinyWithAPostOnThePath(12.0, &post_id);
  const robot::RobotSpec chair = robot::LoadRobotSpec(robot::RobotSpecPath("wheelchair"));
  auto contacts_with_post = [&](const worlds::World* seen) {
    DrivePath path = LoopPath(w, 1, false);
    Simulation sim(w, chair, path.StartPose());
    RouteDriver driver(path, RouteDriverConfig{}, RandomStream(4, "driver"), seen, chair.base.width_m / 2);
    CollisionMonitor monitor(w, chair.base);
    while (driver.progress_m() < 25 && sim.time().seconds() < 60) {
      sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), 0.02));
      for (int i = 0; i < 5; ++i) sim.Step();
      monitor.Check(sim.MapFromBase(), sim.time().seconds(), sim.pedestrians());
    }
    int n = 0;
    for (const CollisionEvent& e : monitor.events()) n += e.object.rfind("pole " + std::to_string(post_id), 0) == 0;
    return n;
  };
  EXPECT_EQ(contacts_with_post(nullptr), 1) << "a blind driver runs into it";
  EXPECT_EQ(contacts_with_post(&w), 0) << "a driver who sees it passes it";
}

// The driver's account of itself, for the error of a drive that never ends: where it is, and the
// nearest scenery with its clearance (a lamp post on the path 0.8 m ahead of the chair's centre).
TEST(RouteDriver, DescribesWhereItIsAndWhatIsNear) {
  int post_id = 0;
  const worlds::World w = TinyWithAPostOnThePath(12.0, &post_id);
  const robot::RobotSpec chair = robot::LoadRobotSpec(robot::RobotSpecPath("wheelchair"));
  RouteDriver driver(LoopPath(w, 1, false), RouteDriverConfig{}, RandomStream(4, "driver"), &w, DrivenRobotOf(chair.base));
  const Eigen::Vector2d at = w.LoopPoint(11.2), t = w.LoopTangent(11.2);
  const Rigid3d pose = Rigid3d::FromRollPitchYaw(Eigen::Vector3d(at.x(), at.y(), 0.0), 0, 0, std::atan2(t.y(), t.x()));
  driver.Command(pose, Time::FromSeconds(1.0), 0.02);
  const std::string text = driver.Describe(pose, Time::FromSeconds(1.0));
  EXPECT_NE(text.find(fmt::format("at ({:.2f}, {:.2f})", at.x(), at.y())), std::string::npos) << text;
  EXPECT_NE(text.find(fmt::format("nearest: pole {}", post_id)), std::string::npos) << text;
  EXPECT_NE(text.find("m from the footprint"), std::string::npos) << text;
  EXPECT_NE(text.find("the sidewalk's edge"), std::string::npos) << text;
}

// The sidewalk's edge (the curb, the property line) is kept to like anything else: the trike stands
// across the sidewalk, its nose 0.13 m inside the edge. Turning back to the path on its 1.7 m
// turning radius would put the nose over the edge, so the footprint check holds it. (World 30's
// lap went over the curb backing up at a corner, and stuck there.)
TEST(RouteDriver, TheFootprintCheckKeepsToTheSidewalk) {
  const worlds::World w = World("tiny");
  const robot::RobotSpec trike = robot::LoadRobotSpec(robot::RobotSpecPath("trike"));
  const DrivenRobot driven = DrivenRobotOf(trike.base);
  const DrivePath path = LoopPath(w, 1, false);
  const double room = std::min(w.spec.loop.offset_from_curb_m, w.spec.grid.sidewalk_width_m - w.spec.loop.offset_from_curb_m);
  const double s0 = 2.0;  // within the driver's first search for its place on the path
  const Eigen::Vector2d t = path.TangentAt(s0), left(-t.y(), t.x());
  for (double side : {1.0, -1.0}) {
    SCOPED_TRACE(side > 0 ? "left" : "right");
    RouteDriver driver(path, RouteDriverConfig{}, RandomStream(2, "driver"), &w, driven);
    Eigen::Vector2d xy = path.PointAt(s0) - side * (driven.footprint.front_m() + 0.13 - room) * left;
    double yaw = std::atan2(t.y(), t.x()) + side * M_PI / 2;
    double worst = -1e9;  // furthest a footprint corner got beyond the edge
    bool checked = false;
    for (int k = 0; k < 300; ++k) {  // 6 s at 50 Hz
      const msgs::VelocityCommand cmd =
          driver.Command(Rigid3d::FromRollPitchYaw(Eigen::Vector3d(xy.x(), xy.y(), 0.0), 0, 0, yaw), Time::FromSeconds(0.02 * k), 0.02);
      checked |= driver.checked();
      // The trike turns no tighter than its steering allows.
      const double w_max = std::abs(cmd.linear_mps) / driven.min_turn_radius_m;
      yaw += std::clamp(cmd.angular_radps, -w_max, w_max) * 0.02;
      xy += cmd.linear_mps * 0.02 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
      for (const Eigen::Vector2d& c : driven.footprint.Corners(Rigid2d(xy, yaw))) {
        double off = 1e9;
        for (double ds = -4; ds <= 8; ds += 0.05) off = std::min(off, (path.PointAt(s0 + ds) - c).norm());
        worst = std::max(worst, off - room);
      }
    }
    EXPECT_TRUE(checked);
    EXPECT_LE(worst, 0.0) << "a corner of the footprint went " << worst << " m beyond the sidewalk's edge";
  }
}

// A parking meter just off the path before every corner of the loop: the driver dodges to the inside
// of the corner. The trike (a steered front wheel, 1.7 m turning radius, tips easily) must neither
// carry the dodge round the corner nor speed up in the middle of the turn: it swung wide over the
// curb and rolled over there.
TEST(RouteDriver, TheTrikeTakesCornersAfterADodgeUpright) {
  worlds::World w = World("tiny");
  double s = 0;
  int corners = 0;
  const size_t n = w.loop.size();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d a = w.loop[k], b = w.loop[(k + 1) % n], c = w.loop[(k + 2) % n];
    s += (b - a).norm();
    const Eigen::Vector2d d1 = (b - a).normalized(), d2 = (c - b).normalized();
    if (d1.dot(d2) > 0.5) continue;  // not a corner
    worlds::Pole meter;
    meter.id = static_cast<int>(w.poles.size());
    meter.type = worlds::PoleType::kParkingMeter;
    const Eigen::Vector2d t = w.LoopTangent(s - 2.5);
    meter.position = w.LoopPoint(s - 2.5) - Eigen::Vector2d(-t.y(), t.x()) * 0.1;  // a little right of the path
    meter.radius_m = 0.05;
    meter.height_m = 1.3;
    w.poles.push_back(meter);
    ++corners;
  }
  ASSERT_GE(corners, 4);
  const robot::RobotSpec trike = robot::LoadRobotSpec(robot::RobotSpecPath("trike"));
  const DrivePath path = LoopPath(w, 1, false);
  Simulation sim(w, trike, path.StartPose());
  RouteDriver driver(path, RouteDriverConfig{}, RandomStream(6, "driver"), &w, DrivenRobotOf(trike.base), &sim.pedestrians());
  CollisionMonitor monitor(w, trike.base);
  double lowest_up = 1, worst = 0;
  while (!driver.done() && sim.time().seconds() < 600) {
    sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), 0.02));
    for (int i = 0; i < 5; ++i) sim.Step();
    monitor.Check(sim.MapFromBase(), sim.time().seconds(), sim.pedestrians());
    lowest_up = std::min(lowest_up, (sim.MapFromBase().rotation() * Eigen::Vector3d::UnitZ()).z());
    if (sim.time().seconds() > 3) worst = std::max(worst, driver.cross_track_m());
  }
  EXPECT_TRUE(driver.done());
  EXPECT_GT(lowest_up, 0.95) << "tilted by " << std::acos(lowest_up) * 180 / M_PI << " degrees";
  EXPECT_LT(worst, 1.0) << "the curb and the facades are 1.25 m from the path";
  for (const CollisionEvent& e : monitor.events()) {
    if (e.object.rfind("pedestrian", 0) != 0) ADD_FAILURE() << "ran into " << e.object << " at " << e.time_s << " s";
  }
}

// A person standing still on the loop path, 12 m from the start, too wide to pass within
// max_dodge_m with clearance: without recovery the driver would wait for her for ever. Passing her,
// the trike (0.85 m wide, its nose 1.5 m ahead of the rear axle) has about 0.15 m to spare between
// her and the fence at the property line: swerving out, its nose must not swing into the fence.
TEST(RouteDriver, PassesAStandingPedestrianWhoBlocksEveryDodge) {
  worlds::World w = World("tiny");
  const auto standing = std::find_if(w.pedestrians.begin(), w.pedestrians.end(), [](const worlds::Pedestrian& p) { return !p.walking; });
  ASSERT_NE(standing, w.pedestrians.end());
  const Eigen::Vector2d xy = w.LoopPoint(12.0);
  standing->path = {xy};
  standing->radius_m = 0.24;
  bool moved = false;
  for (worlds::SceneBody& b : w.bodies) {
    if (b.name == fmt::format("pedestrian_{:03d}", standing->id)) b.position = {xy.x(), xy.y(), w.SurfaceElevation(xy)}, moved = true;
  }
  ASSERT_TRUE(moved);
  struct Outcome {
    double progress_m = 0;
    int recoveries = 0, contacts = 0, scenery = 0;  // contacts with her; with poles, buildings, ...
    std::string scenery_hit;
    bool waited = false;
  };
  auto drive = [&](const std::string& robot_name, const RouteDriverConfig& config) {
    const robot::RobotSpec robot = robot::LoadRobotSpec(robot::RobotSpecPath(robot_name));
    const DrivePath path = LoopPath(w, 1, false);
    Simulation sim(w, robot, path.StartPose());
    RouteDriver driver(path, config, RandomStream(5, "driver"), &w, DrivenRobotOf(robot.base), &sim.pedestrians());
    CollisionMonitor monitor(w, robot.base);
    Outcome o;
    while (driver.progress_m() < 25 && sim.time().seconds() < 120) {
      sim.SetCommand(driver.Command(sim.MapFromBase(), sim.time(), 0.02));
      for (int i = 0; i < 5; ++i) sim.Step();
      monitor.Check(sim.MapFromBase(), sim.time().seconds(), sim.pedestrians());
      o.waited |= driver.waiting();
    }
    o.progress_m = driver.progress_m();
    o.recoveries = driver.recoveries();
    for (const CollisionEvent& e : monitor.events()) {
      if (e.object == fmt::format("pedestrian {}", standing->id)) ++o.contacts;
      if (e.object.rfind("pedestrian", 0) != 0) ++o.scenery, o.scenery_hit += e.object + " ";
    }
    return o;
  };
  for (const char* robot : {"wheelchair", "trike"}) {
    SCOPED_TRACE(robot);
    RouteDriverConfig patient;
    patient.stuck_after_s = 600;  // never recovers
    const Outcome stuck = drive(robot, patient);
    EXPECT_LT(stuck.progress_m, 12.0) << "a driver who only waits never gets past her";
    EXPECT_TRUE(stuck.waited);
    const Outcome passed = drive(robot, RouteDriverConfig{});
    EXPECT_GE(passed.progress_m, 25.0) << "a driver who recovers passes her with a wider berth";
    EXPECT_GE(passed.recoveries, 1);
    EXPECT_EQ(passed.contacts, 0);
    EXPECT_EQ(passed.scenery, 0) << passed.scenery_hit;
  }
}

// The footprint the driver checks: the base's length and width about its origin, which on a
// tricycle is the rear axle.
TEST(RouteDriver, KnowsTheFootprintOfTheRobotItDrives) {
  for (const char* name : {"wheelchair", "trike"}) {
    SCOPED_TRACE(name);
    const robot::BaseSpec base = robot::LoadRobotSpec(robot::RobotSpecPath(name)).base;
    const DrivenRobot r = DrivenRobotOf(base);
    EXPECT_DOUBLE_EQ(r.footprint.front_m() + r.footprint.rear_m(), base.length_m);
    EXPECT_DOUBLE_EQ(2 * r.footprint.half_width_m, base.width_m);
    EXPECT_DOUBLE_EQ(r.response_time_s, base.response_time_s);
  }
  const robot::BaseSpec trike = robot::LoadRobotSpec(robot::RobotSpecPath("trike")).base;
  const DrivenRobot t = DrivenRobotOf(trike);
  // The rear axle is near the back (the nose reaches 1.5 m ahead of it, the tail 0.4 m behind),
  // and the steering turns it about a centre wheelbase / tan(max steer) to the side.
  EXPECT_GT(t.footprint.front_m(), 3 * t.footprint.rear_m());
  EXPECT_NEAR(t.min_turn_radius_m * std::tan(trike.max_steer_rad), trike.wheelbase_m, 1e-12);
  EXPECT_EQ(DrivenRobotOf(robot::LoadRobotSpec(robot::RobotSpecPath("wheelchair")).base).min_turn_radius_m, 0.0);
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
