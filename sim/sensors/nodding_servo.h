// The Dynamixel AX-12A nodding the chair's lidar between two set points (section 5.1.2). Because
// of inertia and the command round trip, sweeps are not deterministic (Fig. 10): each sweep runs
// at the nominal speed times a random factor and pauses at the set point while the next goal is
// sent. The angle is a pure function of time once the seed is fixed.
#pragma once

#include <optional>
#include <vector>

#include "robot/robot_spec.h"
#include "stack/common/random.h"
#include "stack/msgs/servo_angle.h"

namespace sws::sim {

class NoddingServo {
 public:
  NoddingServo(const robot::ServoSpec& spec, RandomStream random);

  // True angle at time t (rad, positive tilts the scan plane up); t must not decrease between calls.
  double AngleAt(Time t);
  // The polled angle reading, when due.
  std::optional<msgs::ServoAngle> Sample(Time now);
  // Times at which a sweep ended (the servo reached a set point), up to the last AngleAt time.
  const std::vector<Time>& sweep_ends() const { return sweep_ends_; }

 private:
  void PlanNextSweep();

  robot::ServoSpec spec_;
  RandomStream random_;
  Duration poll_period_;
  Time next_poll_;
  // Current sweep: dwell from start_ until move_start_, then move from from_ to to_ by end_.
  Time start_, move_start_, end_;
  double from_ = 0.0, to_ = 0.0;
  std::vector<Time> sweep_ends_;
};

}  // namespace sws::sim
