// Simulation: a world and a robot in one MuJoCo model, stepped at a fixed time step. Each step
// applies the motion control module's wheel commands, advances the physics, and moves the
// pedestrians (a PedestrianCrowd that gives way to the robot) to their positions at the new time;
// everything is deterministic for a world, robot and start pose (there is no randomness in the
// physics itself).
//
// The model is built once and owned here (immutable after construction); the data is the
// mutable state.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>

#include "robot/robot_spec.h"
#include "sim/model/model_loader.h"
#include "sim/vehicle/motion_control.h"
#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"
#include "stack/msgs/pose.h"
#include "worlds/pedestrian_crowd.h"
#include "worlds/world.h"

namespace sws::sim {

struct SimulationConfig {
  double timestep_s = 0.004;  // 250 Hz: stable for both robots, half the cost of 500 Hz
  double settle_s = 0.5;  // physics run before time zero so the robot rests on its wheels

  template <class A>
  void Visit(A& a) {
    a("timestep_s", timestep_s, {0.0002, 0.01});
    a("settle_s", settle_s, {0.0, 10.0});
  }
};

// The circle about a base's footprint rectangle at `map_from_base` (a tricycle's origin is on its
// rear axle, so the rectangle's centre is half a wheelbase ahead of it).
worlds::FootprintDisc FootprintDiscOf(const robot::BaseSpec& base, const Rigid3d& map_from_base);

class Simulation {
 public:
  // Places the robot with its base frame on the ground at (x, y) facing `start.rotation()`.
  // Throws InputError when the start is outside the world.
  Simulation(const worlds::World& world, const robot::RobotSpec& robot, const Rigid2d& start,
             const SimulationConfig& config = {});

  void SetCommand(const msgs::VelocityCommand& command) { control_->SetCommand(command); }
  void Step();

  Time time() const { return Time::FromNanoseconds(step_count_ * step_ns_); }
  Duration timestep() const { return Duration::Nanoseconds(step_ns_); }
  // Ground truth: map from base_link (the base frame, on the ground between the measured wheels).
  Rigid3d MapFromBase() const;
  msgs::PoseStamped GroundTruth() const;
  // Measured wheel joint angles (rad, forward positive): left and right.
  double LeftWheelAngle() const { return data_->qpos[left_qpos_]; }
  double RightWheelAngle() const { return data_->qpos[right_qpos_]; }
  // World pose of a site (sensor mount) by name; aborts on an unknown name.
  Rigid3d MapFromSite(const std::string& name) const;

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* mutable_data() { return data_.get(); }
  const worlds::World& world() const { return world_; }
  const robot::RobotSpec& robot() const { return robot_; }
  const MotionControl& motion_control() const { return *control_; }
  // The pedestrians where they are now (what the physics, the sensors and a driver see).
  const worlds::PedestrianCrowd& pedestrians() const { return crowd_; }

 private:
  // Advances the crowd to the current time and sets the pedestrians' mocap poses from it.
  void MovePedestrians();

  const worlds::World& world_;
  robot::RobotSpec robot_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<MotionControl> control_;
  int64_t step_ns_ = 0;
  int64_t step_count_ = 0;
  int robot_body_ = -1;
  int root_dof_ = -1;                              // first dof of the robot's free joint
  std::unordered_map<std::string, int> site_ids_;  // sensor mounts, looked up every step
  int left_qpos_ = -1;
  int right_qpos_ = -1;
  int first_pedestrian_mocap_ = 0;
  worlds::PedestrianCrowd crowd_;
};

}  // namespace sws::sim
