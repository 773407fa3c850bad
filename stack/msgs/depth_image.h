// A depth image from a time-of-flight camera (IFM O3D200: 48 x 60 pixels, 30 x 40 deg).
#pragma once

#include <string>
#include <vector>

#include "stack/common/time.h"

namespace sws::msgs {

struct DepthImage {
  Time stamp;
  std::string frame_id;  // camera frame: x forward (optical axis), y left, z up
  int width = 0;         // columns, left to right as seen from the camera
  int height = 0;        // rows, top to bottom
  double horizontal_fov_rad = 0.0;
  double vertical_fov_rad = 0.0;
  std::vector<float> range_m;  // row-major, distance along each pixel's ray; +inf: no return

  float At(int row, int col) const { return range_m[static_cast<size_t>(row) * width + col]; }
};

}  // namespace sws::msgs
