#include "sim/sensors/nodding_servo.h"

#include <algorithm>
#include <cmath>

namespace sws::sim {

NoddingServo::NoddingServo(const robot::ServoSpec& spec, RandomStream random)
    : spec_(spec), random_(std::move(random)), poll_period_(Duration::Seconds(1.0 / spec.rate_hz)) {
  from_ = spec.upper_rad;  // the first sweep goes down from the upper set point
  to_ = spec.lower_rad;
  start_ = Time();
  move_start_ = start_;
  const double speed = spec.max_speed_radps * std::clamp(1.0 + spec.speed_jitter * random_.Normal(), 0.5, 1.5);
  end_ = move_start_ + Duration::Seconds(std::abs(to_ - from_) / speed);
}

void NoddingServo::PlanNextSweep() {
  sweep_ends_.push_back(end_);
  std::swap(from_, to_);
  start_ = end_;
  move_start_ = start_ + Duration::Seconds(spec_.dwell_s * std::clamp(1.0 + 0.5 * random_.Normal(), 0.2, 2.0));
  const double speed = spec_.max_speed_radps * std::clamp(1.0 + spec_.speed_jitter * random_.Normal(), 0.5, 1.5);
  end_ = move_start_ + Duration::Seconds(std::abs(to_ - from_) / speed);
}

double NoddingServo::AngleAt(Time t) {
  while (t >= end_) PlanNextSweep();
  if (t <= move_start_) return from_;
  const double u = (t - move_start_).seconds() / (end_ - move_start_).seconds();
  // Smooth start and stop (inertia): a cosine velocity profile.
  const double s = 0.5 - 0.5 * std::cos(M_PI * u);
  return from_ + (to_ - from_) * s;
}

std::optional<msgs::ServoAngle> NoddingServo::Sample(Time now) {
  if (now < next_poll_) return std::nullopt;
  next_poll_ = next_poll_ + poll_period_;
  msgs::ServoAngle m;
  m.stamp = now;
  m.angle_rad = AngleAt(now) + spec_.angle_sigma_rad * random_.Normal();
  return m;
}

}  // namespace sws::sim
