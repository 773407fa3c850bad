// `sws calibrate`: fits a range-bearing robot's sensor and odometry description
// (localization::RangeBearingRobot) from a log with ground truth (docs/range-bearing.md).
// Odometry: over windows of window_s, the reported (v, w) integrated against the truth's
// increments: the speed scale by least squares on the distance driven, the turn-rate scale and
// bias on the heading turned, and then the noise a1..a4 by least squares on the squared residuals
// (each window's variance is n dt^2 (a1 v^2 + a2 w^2) for its n odometry steps of dt: the
// description's noise_period_s is the odometry's median period). Sensor: every sighting of a
// landmark with a known id against the truth's pose and the map: the range and bearing noise
// (the residuals' spread, after gross outliers, |e| > 5 MAD, are set aside), the bearing bias
// taken into the mount's yaw, and the range limits and field of view the sightings span (at the
// truth's range and bearing of the landmarks they saw).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "stack/localization/range_bearing_robot.h"

namespace sws::scenarios {

struct CalibrationOptions {
  std::filesystem::path log_file;
  double window_s = 1.0;
  std::optional<double> from_s, to_s;  // fit on this part of the log only (seconds from its start)
  // What is not fitted (the mount's x and y) comes from here; the log's own description when absent.
  std::optional<localization::RangeBearingRobot> start;
};

struct CalibrationResult {
  localization::RangeBearingRobot robot;
  nlohmann::ordered_json report;  // what each fit used and found
};

// Throws InputError for a log that is not a range-bearing one, has no ground truth, or too little
// to fit (fewer than 10 windows of driving, of turning, or 20 sightings with ids).
CalibrationResult CalibrateRangeBearing(const CalibrationOptions& options);

}  // namespace sws::scenarios
