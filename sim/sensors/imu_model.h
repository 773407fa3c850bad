// An IMU: gyro rates in the sensor frame with a constant-plus-random-walk bias and white noise,
// specific force from the body's acceleration, and (when the device estimates it, as the
// 3DM-GX3-45 does) attitude with small roll/pitch noise and a yaw error that drifts.
#pragma once

#include <optional>

#include "robot/robot_spec.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/msgs/imu.h"

namespace sws::sim {

class ImuModel {
 public:
  ImuModel(const robot::ImuSpec& spec, std::string frame_id, RandomStream random);

  // A sample when due at `now`: `map_from_sensor` its true pose, `angular_velocity_map` the
  // true angular velocity and `linear_velocity_map` the true velocity, both in the map frame.
  std::optional<msgs::Imu> Sample(Time now, const Rigid3d& map_from_sensor, const Eigen::Vector3d& angular_velocity_map,
                                  const Eigen::Vector3d& linear_velocity_map);
  const Eigen::Vector3d& gyro_bias() const { return bias_; }

 private:
  robot::ImuSpec spec_;
  std::string frame_id_;
  RandomStream random_;
  Duration period_;
  Time next_;
  Eigen::Vector3d bias_;
  double yaw_error_ = 0.0;
  bool has_last_velocity_ = false;
  Eigen::Vector3d last_velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace sws::sim
