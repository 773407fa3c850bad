#include "sim/sensors/imu_model.h"

#include <cmath>

namespace sws::sim {

ImuModel::ImuModel(const robot::ImuSpec& spec, std::string frame_id, RandomStream random)
    : spec_(spec), frame_id_(std::move(frame_id)), random_(std::move(random)), period_(Duration::Seconds(1.0 / spec.rate_hz)) {
  bias_ = {random_.Normal(0, spec.gyro_bias_sigma_radps), random_.Normal(0, spec.gyro_bias_sigma_radps),
           random_.Normal(0, spec.gyro_bias_sigma_radps)};
}

std::optional<msgs::Imu> ImuModel::Sample(Time now, const Rigid3d& map_from_sensor, const Eigen::Vector3d& w_map,
                                          const Eigen::Vector3d& v_map) {
  if (now < next_) return std::nullopt;
  next_ = next_ + period_;
  const double dt = period_.seconds();
  // Bias random walk, then the measurement.
  for (int i = 0; i < 3; ++i) bias_[i] += spec_.gyro_bias_walk_radps_per_sqrt_s * std::sqrt(dt) * random_.Normal();
  const Eigen::Quaterniond sensor_from_map = map_from_sensor.rotation().conjugate();
  msgs::Imu m;
  m.stamp = now;
  m.frame_id = frame_id_;
  const Eigen::Vector3d noise(random_.Normal(), random_.Normal(), random_.Normal());
  m.angular_velocity_radps = sensor_from_map * w_map + bias_ + spec_.gyro_sigma_radps * noise;
  const Eigen::Vector3d accel_map = has_last_velocity_ ? Eigen::Vector3d((v_map - last_velocity_) / dt) : Eigen::Vector3d::Zero();
  last_velocity_ = v_map;
  has_last_velocity_ = true;
  const Eigen::Vector3d specific_force = sensor_from_map * (accel_map + Eigen::Vector3d(0, 0, 9.81));
  m.linear_acceleration_mps2 =
      specific_force + spec_.accel_sigma_mps2 * Eigen::Vector3d(random_.Normal(), random_.Normal(), random_.Normal());
  if (spec_.reports_orientation) {
    // Yaw error integrates the z bias, bounded by the filter's heading aiding (a 60 s leak).
    yaw_error_ += dt * (bias_.z() - yaw_error_ / 60.0);
    const double s = spec_.orientation_sigma_rad;
    const Eigen::Quaterniond error = Eigen::AngleAxisd(yaw_error_ + s * random_.Normal(), Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(s * random_.Normal(), Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(s * random_.Normal(), Eigen::Vector3d::UnitX());
    m.has_orientation = true;
    m.orientation = (error * map_from_sensor.rotation()).normalized();
    m.orientation_sigma_rad = {s, s, std::max(s, std::abs(yaw_error_))};
  }
  return m;
}

}  // namespace sws::sim
