// Quadrature wheel encoders (4096 CPR on the chair's drive wheels and the trike's rear wheels):
// the wheel joints' angles quantized to 4 x CPR ticks per revolution, sampled at a fixed rate.
// Slip is physical: the simulated wheels slip on the ground (grades, torque limits), so the
// ticks count wheel rotation, not distance travelled, exactly as on the real robot.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "robot/robot_spec.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::sim {

class WheelEncoders {
 public:
  // `left0_rad` / `right0_rad`: wheel angles that read as tick zero.
  WheelEncoders(const robot::EncoderSpec& spec, double left0_rad, double right0_rad);

  // A sample when one is due at `now` (at rate_hz from time zero), from the current wheel angles.
  std::optional<msgs::WheelTicks> Sample(Time now, double left_rad, double right_rad);
  int ticks_per_revolution() const { return ticks_per_rev_; }

 private:
  int64_t Ticks(double angle_rad, double zero_rad) const;

  int ticks_per_rev_;
  Duration period_;
  Time next_;
  double left0_, right0_;
};

}  // namespace sws::sim
