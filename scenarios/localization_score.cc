#include "scenarios/localization_score.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "stack/common/angle.h"
#include "stack/localization/landmark_grid.h"

namespace sws::scenarios {

namespace {

// Errors, failures and the lost flag's record at each update against the true pose there.
void ScoreFailures(const std::vector<LocalizedPose>& trajectory, const std::vector<Rigid2d>& true_pose, const LocalizeConfig& config,
                   TrajectoryScore* s) {
  // A failure: the error above failure_error_m for failure_s (the ground truth decides). The lost
  // flag is scored against it: failures it flagged, and time it was up on an accurate pose.
  bool was_lost = false, was_bad = false, in_failure = false, flagged = false, counted = false;
  Time bad_since;
  for (size_t k = 0; k < trajectory.size(); ++k) {
    const LocalizedPose& p = trajectory[k];
    const Rigid2d& t = true_pose[k];
    const double e = (p.map_from_base.translation() - t.translation()).norm();
    s->errors.push_back(e);
    s->heading.push_back(WrapAngle(p.map_from_base.rotation() - t.rotation()));
    s->lost_events += p.health.lost && !was_lost;
    was_lost = p.health.lost;
    const double dt = k > 0 ? (p.stamp - trajectory[k - 1].stamp).seconds() : 0.0;
    const bool bad = e > config.failure_error_m;
    if (p.health.lost) s->lost_s += dt, s->lost_while_accurate_s += bad ? 0.0 : dt;
    if (bad && !was_bad) bad_since = p.stamp, flagged = false, counted = false;
    flagged = flagged || (bad && p.health.lost);
    if (!bad) in_failure = false;
    if (bad && !in_failure && (p.stamp - bad_since).seconds() >= config.failure_s) {
      ++s->failures;
      in_failure = true;
    }
    if (in_failure && flagged && !counted) ++s->failures_flagged, counted = true;
    was_bad = bad;
  }
}

// The 1D error at reference landmarks (paper section 6.2, Fig. 16): beside a pole the chair
// passes within the segmentation range, at its closest approach, the distance from the
// localized pose to the map's landmark minus the true distance to the true pole. Like the
// paper's tape measure this is relative to the map, so an error the map shares with the
// chair's pose cancels. The poles are the world's (the landmarks of the whole map when the log
// has no world), each paired with the nearest map landmark within match_radius_m; up to
// reference_landmarks of them, spread along the run.
void ScoreOneD(const std::vector<LocalizedPose>& trajectory, const std::vector<Rigid2d>& true_pose,
               const std::vector<Eigen::Vector2d>& true_poles, const std::vector<localization::MapLandmark>& reference,
               const LocalizeConfig& config, TrajectoryScore* s) {
  const std::vector<Eigen::Vector2d>& poles = true_poles;
  const localization::LandmarkGrid reference_grid(reference);
  struct Passing {
    Time t;
    double error;
  };
  // Each pole's closest approach, looking only at the poles in range of each true pose.
  std::vector<localization::MapLandmark> pole_points(poles.size());
  for (size_t i = 0; i < poles.size(); ++i) pole_points[i].mean << poles[i], 0.0;
  const localization::LandmarkGrid pole_grid(std::move(pole_points));
  std::vector<double> closest(poles.size(), 1e300);
  std::vector<size_t> closest_at(poles.size(), 0);
  std::vector<int> near;
  for (size_t k = 0; k < true_pose.size(); ++k) {
    near.clear();
    pole_grid.Query(true_pose[k].translation(), config.segmentation.max_range_m, &near);
    for (int i : near) {
      const double d = (true_pose[k].translation() - pole_grid[static_cast<size_t>(i)].mean.head<2>()).norm();
      if (d < closest[static_cast<size_t>(i)]) closest[static_cast<size_t>(i)] = d, closest_at[static_cast<size_t>(i)] = k;
    }
  }
  std::vector<Passing> passings;
  for (size_t i = 0; i < pole_grid.size(); ++i) {
    if (closest[i] > config.segmentation.max_range_m) continue;
    const Eigen::Vector2d pole = pole_grid[i].mean.head<2>();
    near.clear();
    reference_grid.Query(pole, config.reference_match_radius_m, &near);
    int mapped = -1;
    for (int j : near)
      if (mapped < 0 || (reference_grid[static_cast<size_t>(j)].mean.head<2>() - pole).norm() <
                            (reference_grid[static_cast<size_t>(mapped)].mean.head<2>() - pole).norm())
        mapped = j;
    if (mapped < 0) continue;  // not in the map
    const size_t at = closest_at[i];
    const double estimated =
        (trajectory[at].map_from_base.translation() - reference_grid[static_cast<size_t>(mapped)].mean.head<2>()).norm();
    passings.push_back({trajectory[at].stamp, std::abs(estimated - closest[i])});
  }
  std::sort(passings.begin(), passings.end(), [](const Passing& a, const Passing& b) { return a.t < b.t; });
  std::vector<double>& one_d = s->one_d_errors_m;
  const size_t wanted = std::min(passings.size(), static_cast<size_t>(config.reference_landmarks));
  for (size_t i = 0; i < wanted; ++i) one_d.push_back(passings[i * passings.size() / wanted].error);
}

}  // namespace

TrajectoryScore ScoreTrajectory(const std::vector<LocalizedPose>& trajectory, const PlanarTrack& truth,
                                const std::vector<Eigen::Vector2d>& true_poles, const std::vector<localization::MapLandmark>& reference,
                                const LocalizeConfig& config) {
  TrajectoryScore s;
  for (const LocalizedPose& p : trajectory) s.true_pose.push_back(truth.At(p.stamp));
  ScoreFailures(trajectory, s.true_pose, config, &s);
  ScoreOneD(trajectory, s.true_pose, true_poles, reference, config, &s);
  return s;
}

std::string ErrorsCsv(const std::vector<LocalizedPose>& trajectory, const std::vector<Rigid2d>& true_pose) {
  std::string out = "t_s,error_m,along_track_m,cross_track_m,heading_error_rad,true_x_m,true_y_m,true_yaw_rad\n";
  for (size_t k = 0; k < trajectory.size() && k < true_pose.size(); ++k) {
    const Rigid2d& t = true_pose[k];
    const Eigen::Vector2d d = trajectory[k].map_from_base.translation() - t.translation();
    const Eigen::Vector2d local = t.RotationMatrix().transpose() * d;  // in the true base frame: x ahead, y left
    out += fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.5f},{:.4f},{:.4f},{:.5f}\n", trajectory[k].stamp.seconds(), d.norm(), local.x(),
                       local.y(), WrapAngle(trajectory[k].map_from_base.rotation() - t.rotation()), t.translation().x(),
                       t.translation().y(), t.rotation());
  }
  return out;
}

}  // namespace sws::scenarios
