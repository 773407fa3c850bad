// Importer of a generic range-bearing dataset (docs/datasets.md, "Bring your own"): odometry,
// landmark observations, the landmark map and optionally ground truth, as whitespace-separated
// text files, into a .swslog that `sws localize` runs on with the landmarks as the map.
//   odometry      t_s v_mps w_radps          (or t_s v_mps steer_rad with a wheelbase: w = v tan(steer) / L)
//   observations  t_s landmark_id range_m bearing_rad [radius_m]   (id -1: unknown; robot frame, x forward, CCW)
//   landmarks     id x_m y_m [radius_m]
//   ground truth  t_s x_m y_m theta_rad
// Log streams: odometry (VelocityCommand, the measured v and w), poles (PoleDetections, frame
// base_link, one message per observation time), ground_truth (PoseStamped). Metadata:
// landmarks (JSON [{id, x_m, y_m, radius_m}]; radius -1 when not given), map_origin (a
// placeholder: the files are in local metres).
#pragma once

#include <filesystem>
#include <optional>

#include "stack/io/import/acfr_text.h"

namespace sws::io::import {

struct RangeBearingFiles {
  std::filesystem::path odometry, observations, landmarks;
  std::optional<std::filesystem::path> ground_truth;
  std::optional<double> wheelbase_m;  // the odometry's third column is a steering angle
};

// The placeholder geographic origin of an imported range-bearing log.
inline constexpr GeoOrigin kRangeBearingOrigin{0.0, 0.0, 0.0};

// Reads and checks the files, then writes the log (atomically). Throws InputError naming the
// file and line of anything malformed: a wrong column count, a time that goes back, a negative
// range, a duplicate landmark id, a wheelbase that is not positive.
ImportSummary ImportRangeBearing(const RangeBearingFiles& files, const std::filesystem::path& out);

}  // namespace sws::io::import
