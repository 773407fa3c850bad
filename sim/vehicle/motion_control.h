// The motion control module (the paper's MCM, section 5.1): takes (v, w) commands and turns them
// into wheel speed targets with a realistic response: commands clamped to the robot's limits,
// then a first-order lag and an acceleration limit, as a power chair's controller (or a person
// pedalling a trike) responds. A power chair's motor controller also holds the wheel angle it
// has driven to (proportional-integral speed control, like the brake that holds a parked chair),
// so the chair stops on a ramp instead of creeping down it. The trike's rider does not hold a
// speed that way, but brakes to stand: told to stop, once the response has come down to a crawl,
// the front wheel is held where it is (world 11's lap rolled 6 m down an 8.5 % grade and off the
// curb while its driver waited for a walker).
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
  // A drive wheel of the differential base: its servo's speed target (rad/s) is the wanted speed
  // plus the hold term on how far the wheel lags the angle the wanted speeds integrate to.
  struct DriveWheel {
    int actuator = -1;
    int qpos = -1;             // the wheel joint's angle in data->qpos
    double kv = 0.0;           // the servo's velocity gain (N m s/rad)
    double angle_target = 0.0;  // rad
    double Control(double wanted_radps, double dt, const mjData* d);
  };

  DriveWheel left_, right_;            // differential
  int steer_ = -1;                     // tricycle: the steering servo
  DriveWheel front_;                   // and the driven front wheel (its hold term is the brake)
  bool braking_ = false;
  bool angle_targets_set_ = false;     // the drive wheels' angle targets start where the wheels are
};

}  // namespace sws::sim
