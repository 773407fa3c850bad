// A localization run scored against the ground truth (docs/localization.md): the runner's, not
// the filter's. Position and heading errors at each update; failures (the error above
// failure_error_m for failure_s) and the lost flag's record against them; the paper's 1D error
// at reference landmarks (section 6.2, Fig. 16).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scenarios/localize_run.h"
#include "stack/common/planar_track.h"
#include "stack/localization/landmark_grid.h"

namespace sws::scenarios {

struct TrajectoryScore {
  std::vector<Rigid2d> true_pose;      // the true pose at each update
  std::vector<double> errors;          // position error at each update (m)
  std::vector<double> heading;         // heading error at each update (rad, wrapped)
  std::vector<double> one_d_errors_m;  // at each reference landmark, in the order passed
  int lost_events = 0;                 // times the lost flag went up
  int failures = 0, failures_flagged = 0;  // failures, and those the lost flag was up for
  double lost_s = 0.0, lost_while_accurate_s = 0.0;
};

// truth: the true track; true_poles: where the poles are (the world's); reference: the map's
// landmarks (all of them, before any were dropped), each true pole paired with the nearest
// within reference_match_radius_m.
TrajectoryScore ScoreTrajectory(const std::vector<LocalizedPose>& trajectory, const PlanarTrack& truth,
                                const std::vector<Eigen::Vector2d>& true_poles, const std::vector<localization::MapLandmark>& reference,
                                const LocalizeConfig& config);

// One row per update: the estimate's error against the true pose, along and across the true
// heading (positive: ahead, to the left) and in heading, with the true pose, for plotting where
// and when a run went off (docs/localization.md).
std::string ErrorsCsv(const std::vector<LocalizedPose>& trajectory, const std::vector<Rigid2d>& true_pose);

}  // namespace sws::scenarios
