#include "sim/vehicle/motion_control.h"

#include <algorithm>
#include <cmath>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

int Actuator(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_ACTUATOR, name);
  SWS_CHECK(id >= 0, std::string("robot actuator missing: ") + name);
  return id;
}

// One step of a first-order lag towards target with a rate limit.
double Respond(double current, double target, double dt, double tau, double max_rate) {
  const double desired = current + (target - current) * std::min(1.0, dt / tau);
  return current + std::clamp(desired - current, -max_rate * dt, max_rate * dt);
}

}  // namespace

MotionControl::MotionControl(const robot::BaseSpec& base, const mjModel* model) : base_(base) {
  if (base.kinematics == "tricycle") {
    steer_ = Actuator(model, "steer_servo");
    front_ = Actuator(model, "front_motor");
  } else {
    left_ = Actuator(model, "left_motor");
    right_ = Actuator(model, "right_motor");
  }
}

void MotionControl::Apply(double dt, mjData* d) {
  const double v_target = std::clamp(command_.linear_mps, -base_.max_speed_mps, base_.max_speed_mps);
  const double w_target = std::clamp(command_.angular_radps, -base_.max_yaw_rate_radps, base_.max_yaw_rate_radps);
  v_ = Respond(v_, v_target, dt, base_.response_time_s, base_.max_acceleration_mps2);
  // Yaw acceleration limit: the linear one spread over half the track.
  w_ = Respond(w_, w_target, dt, base_.response_time_s, 2 * base_.max_acceleration_mps2 / base_.track_width_m);
  if (steer_ < 0) {
    const double half = base_.track_width_m / 2;
    d->ctrl[left_] = (v_ - w_ * half) / base_.wheel_radius_m;
    d->ctrl[right_] = (v_ + w_ * half) / base_.wheel_radius_m;
    return;
  }
  // Tricycle: steer so the rear axle turns at w for speed v; drive the front wheel along its heading.
  double steer = std::abs(v_) > 0.05 ? std::atan(w_ * base_.wheelbase_m / v_) : d->ctrl[steer_];
  steer = std::clamp(steer, -base_.max_steer_rad, base_.max_steer_rad);
  d->ctrl[steer_] = steer;
  d->ctrl[front_] = v_ / (std::cos(steer) * base_.front_wheel_radius_m);
}

}  // namespace sws::sim
