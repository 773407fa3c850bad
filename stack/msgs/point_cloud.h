// A 3D point cloud in one frame, e.g. one sweep of the nodding lidar registered into a common
// odometric frame.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stack/common/time.h"

namespace sws::msgs {

struct PointCloud {
  Time stamp;            // time the cloud refers to (end of the sweep)
  std::string frame_id;  // frame of the points
  std::vector<Eigen::Vector3f> points_m;
  std::vector<float> intensities;  // empty, or one per point
  int scan_count = 0;              // 2D scans aggregated into it (nodding lidar sweeps)
};

}  // namespace sws::msgs
