// An inertial measurement: rates and accelerations, and attitude when the device estimates it
// (the trike's 3DM-GX3-45 does; the chair's 3DM-GX1 is used as a gyro).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "stack/common/time.h"

namespace sws::msgs {

struct Imu {
  Time stamp;
  std::string frame_id;
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear_acceleration_mps2 = Eigen::Vector3d::Zero();
  bool has_orientation = false;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // map (ENU) from sensor
  Eigen::Vector3d orientation_sigma_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw
};

}  // namespace sws::msgs
