// A time-of-flight depth camera (IFM O3D200, 48 x 60 pixels, 30 x 40 deg, about 7 Hz, about 6 m)
// by ray casting every pixel at the frame time, with range noise and no return beyond range.
#pragma once

#include <optional>

#include "robot/robot_spec.h"
#include "sim/raycast/ray_caster.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/msgs/depth_image.h"

namespace sws::sim {

class TofCameraModel {
 public:
  TofCameraModel(const robot::TofCameraSpec& spec, RandomStream random);
  std::optional<msgs::DepthImage> Sample(Time now, const Rigid3d& map_from_camera, const RayCaster& rays);

 private:
  robot::TofCameraSpec spec_;
  RandomStream random_;
  Duration period_;
  Time next_;
  std::vector<Eigen::Vector3d> directions_;  // per pixel, camera frame, unit
};

}  // namespace sws::sim
