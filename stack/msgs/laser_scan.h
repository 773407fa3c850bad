// One sweep of a 2D scanning lidar, beam by beam, each with its own time, so motion during the
// sweep can be undone (or, in simulation, is rendered into it as on a real scanner).
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "stack/common/time.h"

namespace sws::msgs {

struct LaserScan {
  Time stamp;                 // time of beam 0
  std::string frame_id;       // sensor frame: x forward, z up, beams counter-clockwise about z
  double angle_min_rad = 0.0;        // angle of beam 0
  double angle_increment_rad = 0.0;  // angle between consecutive beams
  Duration time_increment;           // time between consecutive beams
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<float> ranges_m;     // +inf: no return (nothing hit, dropout, out of range)
  std::vector<float> intensities;  // return strength 0..1, empty when the device gives none

  static constexpr float kNoReturn = std::numeric_limits<float>::infinity();
  size_t size() const { return ranges_m.size(); }
  Time BeamTime(size_t i) const { return stamp + time_increment * static_cast<int64_t>(i); }
  double BeamAngle(size_t i) const { return angle_min_rad + angle_increment_rad * static_cast<double>(i); }
  bool IsReturn(size_t i) const { return std::isfinite(ranges_m[i]); }
};

}  // namespace sws::msgs
