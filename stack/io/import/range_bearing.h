// Importer of a generic range-bearing dataset (docs/datasets.md, "Bring your own"): odometry,
// landmark observations, the landmark map and optionally ground truth, as whitespace-separated
// text files, into a .swslog that `sws localize` runs on with the landmarks as the map.
//   odometry      t_s v_mps w_radps          (or t_s v_mps steer_rad with a wheelbase: w = v tan(steer) / L)
//   observations  t_s landmark_id range_m bearing_rad [radius_m]   (id -1: not read; sensor frame, x forward, CCW;
//                 an id the landmarks do not have, another robot's say, is kept and is no landmark)
//   landmarks     id x_m y_m [radius_m]
//   ground truth  t_s x_m y_m theta_rad
// Log streams: odometry (VelocityCommand, the reported v and w), poles (PoleDetections with their
// landmark ids, frame sensor, one message per observation time), ground_truth (PoseStamped).
// Metadata: landmarks (JSON [{id, x_m, y_m, radius_m}]; radius -1 when not given), map_origin (a
// placeholder: the files are in local metres), range_bearing_robot (the sensor and odometry
// description, localization::RangeBearingRobot as JSON).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "stack/io/import/acfr_text.h"

namespace sws::io::import {

struct RangeBearingFiles {
  std::filesystem::path odometry, observations, landmarks;
  std::optional<std::filesystem::path> ground_truth;
  std::optional<double> wheelbase_m;  // the odometry's third column is a steering angle
  std::string robot_json;  // the sensor and odometry description (RangeBearingRobot as JSON)
};

// The placeholder geographic origin of an imported range-bearing log.
inline constexpr GeoOrigin kRangeBearingOrigin{0.0, 0.0, 0.0};

// Reads and checks the files, then writes the log (atomically). Throws InputError naming the
// file and line of anything malformed: a wrong column count, a time that goes back, a negative
// range, a duplicate landmark id, a wheelbase that is not positive.
// Besides the streams' counts the summary counts observations by their ids: "observations_with_id"
// and "observations_of_other_ids" (ids not among the landmarks).
ImportSummary ImportRangeBearing(const RangeBearingFiles& files, const std::filesystem::path& out);

}  // namespace sws::io::import
