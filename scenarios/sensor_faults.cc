#include "scenarios/sensor_faults.h"

#include <fmt/format.h>

namespace sws::scenarios {

SensorFaults::SensorFaults(std::vector<SensorFault> faults, Time log_start) : faults_(std::move(faults)), log_start_(log_start) {
  for (size_t k = 0; k < faults_.size(); ++k) {
    if (!(faults_[k].to_s > faults_[k].from_s))
      throw InputError(fmt::format("faults[{}] ({}): to_s {} must be after from_s {}", k, faults_[k].kind, faults_[k].to_s,
                                   faults_[k].from_s));
  }
}

bool SensorFaults::Active(const std::string& kind, Time t, double* value) const {
  const double s = (t - log_start_).seconds();
  for (const SensorFault& f : faults_) {
    if (f.kind != kind || s < f.from_s || s >= f.to_s) continue;
    if (value) *value = f.value_radps;
    return true;
  }
  return false;
}

bool SensorFaults::Keep(const msgs::LaserScan& scan) const { return !Active("lidar_blackout", scan.stamp); }

void SensorFaults::Apply(msgs::Imu& imu) const {
  double bias = 0.0;
  if (Active("gyro_bias", imu.stamp, &bias)) imu.angular_velocity_radps.z() += bias;
}

void SensorFaults::Apply(msgs::WheelTicks& ticks) {
  const int64_t raw = ticks.left_ticks;
  const bool stuck = Active("encoder_stuck", ticks.stamp);
  if (stuck && !left_stuck_) left_stuck_at_ = raw;
  if (!stuck && left_stuck_) left_lost_ += raw - left_stuck_at_;
  left_stuck_ = stuck;
  ticks.left_ticks = (stuck ? left_stuck_at_ : raw) - left_lost_;
}

}  // namespace sws::scenarios
