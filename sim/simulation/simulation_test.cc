#include "sim/simulation/simulation.h"

#include <gtest/gtest.h>

#include "sim/simulation/collision_monitor.h"
#include "worlds/world_generator.h"

namespace sws::sim {
namespace {

worlds::World World(const std::string& name) { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath(name)); }

robot::RobotSpec Robot(const std::string& name) { return robot::LoadRobotSpec(robot::RobotSpecPath(name)); }

Rigid2d LoopStart(const worlds::World& w, double s) {
  const Eigen::Vector2d p = w.LoopPoint(s), t = w.LoopTangent(s);
  return Rigid2d(p, std::atan2(t.y(), t.x()));
}

void Drive(Simulation& sim, double v, double w, double seconds) {
  msgs::VelocityCommand cmd;
  cmd.linear_mps = v;
  cmd.angular_radps = w;
  sim.SetCommand(cmd);
  const int steps = static_cast<int>(seconds / sim.timestep().seconds());
  for (int i = 0; i < steps; ++i) sim.Step();
}

// Normal force (N) of the ground on a geom, summed over its contacts.
double GroundForceOn(const Simulation& sim, const char* geom) {
  const int id = mj_name2id(sim.model(), mjOBJ_GEOM, geom);
  double total = 0;
  for (int i = 0; i < sim.data()->ncon; ++i) {
    const mjContact& c = sim.data()->contact[i];
    if (c.geom1 != id && c.geom2 != id) continue;
    mjtNum f[6];
    mj_contactForce(sim.model(), sim.data(), i, f);
    total += f[0];
  }
  return total;
}

}  // namespace

TEST(Simulation, RobotsSettleOnTheirWheelsWithoutWarnings) {
  const worlds::World w = World("tiny");
  for (const char* name : {"wheelchair", "trike"}) {
    SCOPED_TRACE(name);
    Simulation sim(w, Robot(name), LoopStart(w, 5.0));
    Drive(sim, 0, 0, 1.0);
    const Rigid3d pose = sim.MapFromBase();
    const Eigen::Vector2d xy = pose.translation().head<2>();
    // Resting on the sidewalk: base frame on the surface, level, not moving.
    EXPECT_NEAR(pose.translation().z(), w.SurfaceElevation(xy), 0.02);
    EXPECT_NEAR((pose.rotation() * Eigen::Vector3d::UnitZ()).z(), 1.0, 1e-3);
    EXPECT_LT(sim.GroundTruth().linear_velocity_mps.norm(), 0.01);
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(sim.data()->warning[i].number, 0);
  }
}

TEST(Simulation, WheelchairDrivesStraightAndItsWheelsMeasureTheDistance) {
  const worlds::World w = World("tiny");
  const robot::RobotSpec chair = Robot("wheelchair");
  Simulation sim(w, chair, LoopStart(w, 3.0));
  const Rigid3d start = sim.MapFromBase();
  const double left0 = sim.LeftWheelAngle(), right0 = sim.RightWheelAngle();
  Drive(sim, 1.0, 0.0, 8.0);
  const Rigid3d end = sim.MapFromBase();
  const double distance = (end.translation() - start.translation()).head<2>().norm();
  // The controller's lag (0.2 s) and acceleration limit (0.8 m/s^2) cost about 0.8 m of 8.
  EXPECT_GT(distance, 6.8);
  EXPECT_LT(distance, 8.0);
  EXPECT_NEAR(sim.GroundTruth().linear_velocity_mps.norm(), 1.0, 0.03);
  EXPECT_NEAR(AngleDifference(end.Yaw(), start.Yaw()), 0.0, 0.02);
  // Flat straight driving without slip: wheel rotation x radius is the distance within 1 %.
  const double wheel_distance = 0.5 * ((sim.LeftWheelAngle() - left0) + (sim.RightWheelAngle() - right0)) * chair.base.wheel_radius_m;
  EXPECT_NEAR(wheel_distance, distance, 0.01 * distance);
}

TEST(Simulation, BothRobotsTurnAtTheCommandedRate) {
  const worlds::World w = World("tiny");
  for (const char* name : {"wheelchair", "trike"}) {
    SCOPED_TRACE(name);
    Simulation sim(w, Robot(name), LoopStart(w, 3.0));
    Drive(sim, 0.8, 0.0, 2.0);
    const double yaw0 = sim.MapFromBase().Yaw();
    Drive(sim, 0.8, 0.3, 3.0);
    const double turned = AngleDifference(sim.MapFromBase().Yaw(), yaw0);
    // 3 s at 0.3 rad/s less the response lag; the yaw rate itself settles at the command.
    EXPECT_GT(turned, 0.7);
    EXPECT_LT(turned, 0.95);
    EXPECT_NEAR(sim.GroundTruth().angular_velocity_radps.z(), 0.3, 0.03);
  }
}

TEST(Simulation, SameInputsGiveTheSameTrajectory) {
  const worlds::World w = World("tiny");
  auto run = [&] {
    Simulation sim(w, Robot("wheelchair"), LoopStart(w, 3.0));
    Drive(sim, 1.0, 0.1, 3.0);
    return sim.MapFromBase().translation();
  };
  EXPECT_EQ(run(), run());
}

TEST(Simulation, AWalkingPedestrianGoesAroundAChairStandingInItsWayInsteadOfPushingIt) {
  const worlds::World w = World("lehigh_loop");
  size_t k = 0;
  while (!w.pedestrians[k].walking) ++k;
  const worlds::Pedestrian& p = w.pedestrians[k];
  // The chair parked across the person's path, 5 s of walking ahead of where it starts.
  const Eigen::Vector2d on_path = p.PositionAt(5.0);
  const Rigid2d parked(on_path, p.HeadingAt(5.0) + M_PI / 2);
  Simulation sim(w, Robot("wheelchair"), parked);
  CollisionMonitor monitor(w, sim.robot().base);
  double closest = 1e9;
  const int steps = static_cast<int>(20.0 / sim.timestep().seconds());
  for (int i = 0; i < steps; ++i) {
    sim.Step();
    monitor.Check(sim.MapFromBase(), sim.time().seconds(), sim.pedestrians());
    closest = std::min(closest, (sim.pedestrians().Position(k) - on_path).norm());
  }
  EXPECT_TRUE(monitor.events().empty()) << monitor.events().front().object << " at " << monitor.events().front().time_s << " s";
  // The chair stays where it would have stood had nobody walked by (a parked chair creeps a few
  // millimetres a second on a grade; a push moves it metres).
  worlds::World empty = w;
  empty.pedestrians[k].path = {Eigen::Vector2d(1e4, 1e4)};
  Simulation alone(empty, Robot("wheelchair"), parked);
  for (int i = 0; i < steps; ++i) alone.Step();
  EXPECT_LT((sim.MapFromBase().translation() - alone.MapFromBase().translation()).norm(), 0.005);
  // It came up to the chair, waited while stepping aside, and walked on.
  EXPECT_LT(closest, 2.0);
  EXPECT_GT(sim.pedestrians().WaitedS(k), 0.3);
  EXPECT_GT((sim.pedestrians().Position(k) - on_path).norm(), 5.0);
}

// A mid-wheel-drive chair rides on its drive wheels: over the dip where the street meets a curb
// ramp, rigid casters front and rear would lift the drive wheels off the ground and the chair
// would coast on its frictionless casters. Its caster suspension keeps weight on the drive wheels
// through the dip, and a chair stopped on the ramp stays where it stopped.
TEST(Simulation, TheWheelchairKeepsTractionOnACurbRampAndStopsOnIt) {
  const worlds::World w = World("tiny");
  const robot::RobotSpec chair = Robot("wheelchair");
  ASSERT_FALSE(w.ramps.empty());
  const worlds::Ramp& ramp = w.ramps.front();
  const Eigen::Vector2d foot = ramp.curb_center + ramp.outward * ramp.length_m;  // the dip
  const Rigid2d start(foot + ramp.outward * 1.5, std::atan2(-ramp.outward.y(), -ramp.outward.x()));
  Simulation sim(w, chair, start);
  Drive(sim, 0, 0, 0.5);
  const double weight = chair.base.mass_kg * 9.81;
  msgs::VelocityCommand cmd;
  cmd.linear_mps = 0.5;
  sim.SetCommand(cmd);
  double least_share = 1e9;
  // Drive until the axle is 0.5 m up the ramp: the casters and the axle cross the dip.
  while ((sim.MapFromBase().translation().head<2>() - foot).dot(-ramp.outward) < 0.5) {
    ASSERT_LT(sim.time().seconds(), 12.0) << "the chair did not climb the ramp";
    sim.Step();
    const double along = (sim.MapFromBase().translation().head<2>() - foot).dot(-ramp.outward);
    if (std::abs(along) < 0.6) {
      const double drive = GroundForceOn(sim, "robot_left_wheel_tire") + GroundForceOn(sim, "robot_right_wheel_tire");
      least_share = std::min(least_share, drive / weight);
    }
  }
  EXPECT_GT(least_share, 0.4) << "the drive wheels carried too little of the chair's weight in the dip";
  // Stopped on the ramp: it must not roll back down (a real chair's motors hold it).
  Drive(sim, 0, 0, 1.0);
  const Eigen::Vector3d stopped = sim.MapFromBase().translation();
  Drive(sim, 0, 0, 3.0);
  EXPECT_LT((sim.MapFromBase().translation() - stopped).norm(), 0.02);
}

// The trike's rider brakes to stand on a grade: lehigh_loop world 11's 8.5 % downhill sidewalk,
// where a stop to wait for a walker once rolled the trike 6 m and off the curb.
TEST(Simulation, TheTrikeStopsAndStandsOnADownhillGrade) {
  const worlds::World w = worlds::LoadAndGenerateWorld(worlds::WorldSpecPath("lehigh_loop"), 11);
  const Eigen::Vector2d at(148.5, 40.0), ahead(148.5, 41.0);
  const double grade = w.SurfaceElevation(at) - w.SurfaceElevation(ahead);
  ASSERT_GT(grade, 0.07) << "no longer a steep downhill: pick another place";
  Simulation sim(w, Robot("trike"), Rigid2d(at, M_PI / 2));
  Drive(sim, 1.0, 0, 4.0);
  ASSERT_GT(sim.MapFromBase().translation().y(), 42.0) << "the trike did not drive";
  Drive(sim, 0, 0, 4.0);  // brakes
  const Eigen::Vector3d stopped = sim.MapFromBase().translation();
  Drive(sim, 0, 0, 10.0);
  EXPECT_LT((sim.MapFromBase().translation() - stopped).norm(), 0.05);
  EXPECT_LT(sim.GroundTruth().linear_velocity_mps.norm(), 0.01);
}

TEST(Simulation, StartOutsideTheWorldIsAnInputError) {
  const worlds::World w = World("tiny");
  EXPECT_THROW(Simulation(w, Robot("wheelchair"), Rigid2d(1e4, 0, 0)), InputError);
}

TEST(CollisionMonitor, CountsContactsWithPolesBuildingsAndPedestriansOnce) {
  const worlds::World w = World("tiny");
  const robot::RobotSpec chair = Robot("wheelchair");
  CollisionMonitor monitor(w, chair.base);
  worlds::PedestrianCrowd crowd(w);
  // On the loop, clear of everything: no contact.
  const Rigid2d clear = LoopStart(w, 3.0);
  EXPECT_EQ(monitor.Check(Rigid3d::FromTranslation({clear.translation().x(), clear.translation().y(), 0}), 0.0, crowd), 0)
      << (monitor.events().empty() ? "" : monitor.events().front().object);
  // Standing on a pole: one contact, counted once however long it lasts.
  const worlds::Pole& pole = w.poles.front();
  const Rigid3d on_pole = Rigid3d::FromTranslation({pole.position.x() + 0.3, pole.position.y(), 0});
  EXPECT_GE(monitor.Check(on_pole, 1.0, crowd), 1);
  monitor.Check(on_pole, 1.1, crowd);
  ASSERT_EQ(monitor.events().size(), 1u);
  EXPECT_EQ(monitor.events()[0].object.rfind("pole 0", 0), 0u) << monitor.events()[0].object;
  // Inside a building.
  const Eigen::Vector2d b = w.buildings.front().footprint.center();
  EXPECT_GE(monitor.Check(Rigid3d::FromTranslation({b.x(), b.y(), 0}), 2.0, crowd), 1);
  EXPECT_EQ(monitor.events().back().object, "building 0");
  // A walking pedestrian, where the crowd has it at t.
  crowd.AdvanceTo(50.0, [](double) { return worlds::FootprintDisc{{1e6, 1e6}, 0.65}; });
  for (size_t k = 0; k < w.pedestrians.size(); ++k) {
    if (!w.pedestrians[k].walking) continue;
    const Eigen::Vector2d at = crowd.Position(k);
    monitor.Check(Rigid3d::FromTranslation({at.x(), at.y(), 0}), 50.0, crowd);
    EXPECT_EQ(monitor.events().back().object, "pedestrian " + std::to_string(w.pedestrians[k].id));
    break;
  }
}

}  // namespace sws::sim
