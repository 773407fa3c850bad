// A timestamped pose of a frame in another (ground truth, or an estimate with covariance).
#pragma once

#include <Eigen/Core>
#include <string>

#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"

namespace sws::msgs {

struct PoseStamped {
  Time stamp;
  std::string parent_frame = "map";
  std::string child_frame = "base_link";
  Rigid3d parent_from_child;
  Eigen::Vector3d linear_velocity_mps = Eigen::Vector3d::Zero();   // in the parent frame
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();  // in the parent frame
};

}  // namespace sws::msgs
