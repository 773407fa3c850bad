// The motion control module (the paper's MCM, section 5.1): takes (v, w) commands and turns them
// into wheel speed targets with a realistic response: commands clamped to the robot's limits,
// then a first-order lag and an acceleration limit, as a power chair's controller (or a person
// pedalling a trike) responds.
#pragma once

#include <mujoco/mujoco.h>

#include "robot/robot_spec.h"
#include "stack/msgs/velocity_command.h"

namespace sws::sim {

class MotionControl {
 public:
  // Looks up the robot's actuators in `model` (see robot_mjcf.h). Aborts if they are missing.
  MotionControl(const robot::BaseSpec& base, const mjModel* model);

  void SetCommand(const msgs::VelocityCommand& command) { command_ = command; }
  // Advances the response by dt and writes actuator controls into data->ctrl.
  void Apply(double dt_s, mjData* data);

  // The (v, w) the controller is currently driving towards, after limits and lag.
  double linear_mps() const { return v_; }
  double angular_radps() const { return w_; }

 private:
  robot::BaseSpec base_;
  msgs::VelocityCommand command_;
  double v_ = 0.0;
  double w_ = 0.0;
  int left_ = -1, right_ = -1, steer_ = -1, front_ = -1;  // actuator ids
};

}  // namespace sws::sim
