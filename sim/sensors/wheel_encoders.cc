#include "sim/sensors/wheel_encoders.h"

#include <numbers>

namespace sws::sim {

WheelEncoders::WheelEncoders(const robot::EncoderSpec& spec, double left0_rad, double right0_rad)
    : ticks_per_rev_(4 * spec.counts_per_revolution),
      period_(Duration::Seconds(1.0 / spec.rate_hz)),
      left0_(left0_rad),
      right0_(right0_rad) {}

int64_t WheelEncoders::Ticks(double angle_rad, double zero_rad) const {
  return static_cast<int64_t>(std::floor((angle_rad - zero_rad) / (2 * std::numbers::pi) * ticks_per_rev_));
}

std::optional<msgs::WheelTicks> WheelEncoders::Sample(Time now, double left_rad, double right_rad) {
  if (now < next_) return std::nullopt;
  next_ = next_ + period_;
  msgs::WheelTicks m;
  m.stamp = now;
  m.left_ticks = Ticks(left_rad, left0_);
  m.right_ticks = Ticks(right_rad, right0_);
  m.ticks_per_revolution = ticks_per_rev_;
  return m;
}

}  // namespace sws::sim
