// Importer of the Sydney Victoria Park set (ACFR; ../shared/datasets/victoria_park/SOURCE.md):
// the Ute's 40 Hz dead reckoning, the raw 5 Hz GPS (outliers kept: the consumer filters) and the
// ACFR detector's tree sightings, on the set's common clock (t_s from the first GPS fix).
//
// Log streams: odometry (SpeedSteering, frame base_link), gps (GpsFix, frame gps: local east/north
// placed on the globe at a placeholder origin, see kVictoriaParkPlaceholderOrigin), trees
// (PoleDetections, frame lidar, one message per scan that saw a tree). Metadata: dataset,
// map_origin, vehicle, dataset_clock. docs/datasets.md has the details.
#pragma once

#include <filesystem>
#include <vector>

#include "stack/common/map_frame.h"
#include "stack/io/import/acfr_text.h"
#include "stack/msgs/pole_detections.h"
#include "stack/msgs/speed_steering.h"

namespace sws::io::import {

// Not the true origin of the local frame (the set does not give one): a point in Victoria Park,
// Sydney, so the GPS lands in the right UTM zone and shows in the right place on a web map.
inline constexpr GeoOrigin kVictoriaParkPlaceholderOrigin{-33.8860, 151.1910, 0.0};
// 1-sigma horizontal error written into each GPS fix's covariance: the set's GPS is metre-level
// with jumps (SOURCE.md); the vertical is not recorded (sigma 10 m).
inline constexpr double kVictoriaParkGpsSigmaM = 1.0;

struct VictoriaParkData {
  std::vector<msgs::SpeedSteering> odometry;
  std::vector<LocalFix> gps;
  std::vector<msgs::PoleDetections> trees;  // frame "lidar"; bearing REP-103, radius = diameter / 2
};

// Reads DIR/text/odometry.txt, DIR/text/gps.txt and DIR/tree_detections/measurements.dat.
// Throws InputError for a missing folder or file (naming it), a malformed row or a time that
// goes back (naming file and line), a tree row with a negative range or diameter or a bearing
// outside [0, pi].
VictoriaParkData ReadVictoriaPark(const std::filesystem::path& dir);

// Reads the set and writes it to `out` (atomically: on any error no file is left).
ImportSummary ImportVictoriaPark(const std::filesystem::path& dir, const std::filesystem::path& out);

}  // namespace sws::io::import
