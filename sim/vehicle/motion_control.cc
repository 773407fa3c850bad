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

// The chair controller's integral action: torque per radian the wheel lags its integrated target
// (N m/rad), and the lag it remembers at most (rad), so a wheel held against a curb does not wind
// up. 200 N m/rad holds 190 kg on an 8 % curb ramp with the wheels 0.07 rad (1 cm) back.
constexpr double kHoldGainNmPerRad = 200.0;
constexpr double kMaxHoldLagRad = 0.25;
// The trike's rider brakes when told to stop and the response is below this (m/s).
constexpr double kBrakeBelowMps = 0.05;

}  // namespace

MotionControl::MotionControl(const robot::BaseSpec& base, const mjModel* model) : base_(base) {
  const auto wheel = [&](DriveWheel* w, const char* name) {
    w->actuator = Actuator(model, name);
    w->qpos = model->jnt_qposadr[model->actuator_trnid[2 * w->actuator]];
    w->kv = model->actuator_gainprm[mjNGAIN * w->actuator];
  };
  if (base.kinematics == "tricycle") {
    steer_ = Actuator(model, "steer_servo");
    wheel(&front_, "front_motor");
  } else {
    wheel(&left_, "left_motor");
    wheel(&right_, "right_motor");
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
    if (!angle_targets_set_) {
      left_.angle_target = d->qpos[left_.qpos];
      right_.angle_target = d->qpos[right_.qpos];
      angle_targets_set_ = true;
    }
    d->ctrl[left_.actuator] = left_.Control((v_ - w_ * half) / base_.wheel_radius_m, dt, d);
    d->ctrl[right_.actuator] = right_.Control((v_ + w_ * half) / base_.wheel_radius_m, dt, d);
    return;
  }
  // Tricycle: steer so the rear axle turns at w for speed v; drive the front wheel along its heading.
  double steer = std::abs(v_) > 0.05 ? std::atan(w_ * base_.wheelbase_m / v_) : d->ctrl[steer_];
  steer = std::clamp(steer, -base_.max_steer_rad, base_.max_steer_rad);
  d->ctrl[steer_] = steer;
  // The rider brakes once told to stop and down to a crawl, and lets go when told to move.
  const bool brake = v_target == 0.0 && std::abs(v_) < kBrakeBelowMps;
  if (brake && !braking_) front_.angle_target = d->qpos[front_.qpos];
  braking_ = brake;
  d->ctrl[front_.actuator] = braking_ ? front_.Control(0.0, dt, d) : v_ / (std::cos(steer) * base_.front_wheel_radius_m);
}

double MotionControl::DriveWheel::Control(double wanted_radps, double dt, const mjData* d) {
  const double angle = d->qpos[qpos];
  angle_target += wanted_radps * dt;
  const double lag = std::clamp(angle_target - angle, -kMaxHoldLagRad, kMaxHoldLagRad);
  angle_target = angle + lag;  // anti-windup
  return wanted_radps + kHoldGainNmPerRad / kv * lag;
}

}  // namespace sws::sim
