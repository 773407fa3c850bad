// Poles (tree trunks, posts) detected in one scan, each as the polar position of its centre in
// the sensor frame, with a size signature.
#pragma once

#include <string>
#include <vector>

#include "stack/common/time.h"

namespace sws::msgs {

struct PoleDetection {
  double range_m = 0.0;      // sensor origin to the pole's centre
  double bearing_rad = 0.0;  // REP-103: 0 = sensor x (forward), counter-clockwise positive, (-pi, pi]
  double radius_m = -1.0;    // signature: the pole's radius; < 0 when unknown
  int landmark_id = -1;      // the landmark's id when the sensor tells it (a barcode, a tag); -1 when not
};

struct PoleDetections {
  Time stamp;            // time of the scan the poles were found in
  std::string frame_id;  // sensor frame of range and bearing
  std::vector<PoleDetection> detections;
};

}  // namespace sws::msgs
