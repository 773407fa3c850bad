#include "stack/localization/wheel_gyro_odometry.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "stack/localization/velocity_motion_model.h"

namespace sws::localization {

namespace {
constexpr double kGravity = 9.80665;  // m/s^2

// Takes the readings up to `to` off the front of `readings`; returns the sum and count of those
// after `from` (a step's).
std::pair<double, int> TakeStep(std::deque<std::pair<Time, double>>& readings, Time from, Time to) {
  std::pair<double, int> taken{0.0, 0};
  while (!readings.empty() && readings.front().first <= to) {
    if (readings.front().first > from) taken.first += readings.front().second, ++taken.second;
    readings.pop_front();
  }
  return taken;
}
}  // namespace

void WheelGyroOdometry::AddImu(const msgs::Imu& imu) {
  gyro_.push_back({imu.stamp, imu.angular_velocity_radps.z()});
  if (imu.linear_acceleration_mps2.norm() > 0.5 * kGravity) forward_.push_back({imu.stamp, imu.linear_acceleration_mps2.x()});
}

std::optional<OdometryStep> WheelGyroOdometry::AddTicks(const msgs::WheelTicks& ticks) {
  if (!last_) {
    last_ = ticks;
    last_motion_ = ticks.stamp;
    TakeStep(gyro_, ticks.stamp, ticks.stamp);
    TakeStep(forward_, ticks.stamp, ticks.stamp);
    return std::nullopt;
  }
  OdometryStep step;
  step.from = last_->stamp;
  step.to = ticks.stamp;
  const double dt = (step.to - step.from).seconds();
  const double per_tick = 2.0 * M_PI * config_.wheel_radius_m / std::max(1, ticks.ticks_per_revolution);
  const double dl = static_cast<double>(ticks.left_ticks - last_->left_ticks) * per_tick;
  const double dr = static_cast<double>(ticks.right_ticks - last_->right_ticks) * per_tick;
  // The gyro's readings over the step, and the accelerometer's forward ones.
  const auto [sum, n] = TakeStep(gyro_, step.from, step.to);
  const auto [forward_sum, forward_n] = TakeStep(forward_, step.from, step.to);
  const bool moving = dl != 0.0 || dr != 0.0;
  if (moving) last_motion_ = step.to;
  if (!moving && n > 0 && (step.to - last_motion_).seconds() >= config_.stationary_s) {
    standing_sum_ += sum;
    standing_count_ += n;
    const double memory = config_.bias_memory_samples;
    if (standing_count_ > memory) {
      standing_sum_ *= memory / standing_count_;
      standing_count_ = memory;
    }
    bias_ = standing_sum_ / standing_count_;
  }
  // Gyrodometry: the encoders' turn rate (with the track learnt from the gyro), the gyro's while
  // the two disagree.
  const double raw_encoder_rate = dt > 0 ? (dr - dl) / config_.track_width_m / dt : 0.0;
  const double encoder_rate = raw_encoder_rate / track_scale_;
  const bool gyro = config_.use_gyro && n > 0;
  const double gyro_rate = gyro ? sum / n - bias_ : 0.0;
  const bool slipping = gyro && moving && std::abs(encoder_rate - gyro_rate) > config_.slip_threshold_radps;
  if (moving && gyro && dt > 0 && !slipping) {
    if (config_.moving_bias_time_constant_s > 0 && std::abs(encoder_rate) < config_.straight_max_turn_radps)
      bias_ += std::min(1.0, dt / config_.moving_bias_time_constant_s) * (sum / n - encoder_rate - bias_);
    if (config_.track_time_constant_s > 0 && std::abs(gyro_rate) > config_.track_min_turn_radps)
      track_scale_ += std::min(1.0, dt / config_.track_time_constant_s) * (raw_encoder_rate / gyro_rate - track_scale_);
  }
  if (dt > 0) {
    step.v_mps = (dl + dr) / 2.0 / dt;
    // One encoder still while the other rolls and the gyro disagrees: a stuck encoder (a wheel in
    // contact moving the chair a few millimetres turns a 4096-count encoder). The moving wheel
    // and the gyro give the speed, as good as the odometry without a fault.
    const double stuck_min_m = config_.stuck_encoder_min_m;
    const bool stuck = slipping && stuck_min_m > 0 &&
                       ((dl == 0.0 && std::abs(dr) >= stuck_min_m) || (dr == 0.0 && std::abs(dl) >= stuck_min_m));
    if (stuck) {
      const double half_track_turn = gyro_rate * config_.track_width_m * track_scale_ / 2.0;
      step.v_mps = dl == 0.0 ? dr / dt - half_track_turn : dl / dt + half_track_turn;
      ++stuck_encoder_steps_;
    }
    step.slipping = slipping && !stuck;
    step.gyro = slipping;  // a slip or a stuck encoder: the turn comes from the gyro
    step.omega_radps = slipping ? gyro_rate : encoder_rate;
    // The grade: the forward specific force is g sin(grade) plus the chair's own acceleration.
    if (config_.grade_time_constant_s > 0 && forward_n > 0) {
      const double sine = (forward_sum / forward_n - (step.v_mps - last_speed_) / dt) / kGravity;
      grade_sine_ += std::min(1.0, dt / config_.grade_time_constant_s) * (std::clamp(sine, -0.5, 0.5) - grade_sine_);
    }
    last_speed_ = step.v_mps;
    step.v_mps *= std::sqrt(1.0 - grade_sine_ * grade_sine_);
    pose_ = DriveArc(pose_, step.v_mps, step.omega_radps, dt);
  }
  last_ = ticks;
  return step;
}

}  // namespace sws::localization
