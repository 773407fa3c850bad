// The robot's MuJoCo bodies, joints and actuators, built from its RobotSpec and added to a world
// model. Wheels collide with the ground as spheres (exact sphere-box contacts, fast and robust
// on curbs and ramps) and are drawn as cylinders; the chair's casters are frictionless spheres
// (condim 1 with priority over the ground's), which behave as free-swivelling casters. Sensor mounts are sites on the base body.
//
// Names (used by the simulator): body "robot" with a free joint "robot_root"; differential:
// hinge joints "robot_left_wheel", "robot_right_wheel" and velocity actuators "left_motor",
// "right_motor"; tricycle: "robot_rear_left_wheel", "robot_rear_right_wheel" (passive, with the
// encoders), "robot_steer" with position actuator "steer_servo", "robot_front_wheel" with
// velocity actuator "front_motor". A site per sensor, named after the sensor.
#pragma once

#include "robot/robot_spec.h"
#include "stack/common/rigid_transform.h"
#include "worlds/mjcf_writer.h"

namespace sws::sim {

// Robot geoms sit in this group: sensors do not see the robot that carries them.
inline constexpr int kRobotGeomGroup = 5;

// MJCF for the robot standing with its base frame (on the ground, between the measured wheels)
// at `map_from_base`.
worlds::MjcfAdditions RobotMjcf(const robot::RobotSpec& spec, const Rigid3d& map_from_base);

}  // namespace sws::sim
