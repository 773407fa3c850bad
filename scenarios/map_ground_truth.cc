#include "scenarios/map_ground_truth.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "stack/common/error.h"
#include "stack/msgs/pose.h"

namespace sws::scenarios {

mapping::PoseTrack GroundTruthPoseTrack(const io::LogReader& log, const mapping::TrikeStreams& streams) {
  if (!log.FindStream(streams.ground_truth))
    throw InputError(log.path().string() + ": no '" + streams.ground_truth + "' stream (ground truth exists in simulated logs only)");
  std::vector<mapping::PoseSample> samples;
  for (const msgs::PoseStamped& p : log.Read<msgs::PoseStamped>(streams.ground_truth)) {
    mapping::PoseSample s;
    s.stamp = p.stamp;
    const Eigen::Vector2d yaw_pitch = mapping::YawPitch(p.parent_from_child.rotation());
    s.state << p.parent_from_child.translation(), yaw_pitch(0), yaw_pitch(1);
    s.covariance = mapping::TrikePoseEkf::Covariance::Identity() * 1e-6;
    s.roll_rad = mapping::Roll(p.parent_from_child.rotation());
    samples.push_back(s);
  }
  return mapping::PoseTrack(std::move(samples));
}

MapPoseErrors ScoreMapPoses(const io::LogReader& log, const mapping::MapBuildResult& r) {
  MapPoseErrors e;
  const mapping::TrikeStreams streams;
  const io::StreamInfo* gt = log.FindStream(streams.ground_truth);
  if (!gt || gt->count == 0) return e;
  const std::vector<msgs::PoseStamped> truth = log.Read<msgs::PoseStamped>(streams.ground_truth);
  // At every true pose the track covers.
  const auto track_error = [&](const mapping::PoseTrack& track) {
    double sum = 0, worst = 0;
    int n = 0;
    for (const msgs::PoseStamped& p : truth) {
      if (!track.Covers(p.stamp)) continue;
      const double d = (track.At(p.stamp).state.head<2>() - p.parent_from_child.translation().head<2>()).norm();
      sum += d * d;
      worst = std::max(worst, d);
      ++n;
    }
    return n > 0 ? std::pair(std::sqrt(sum / n), worst) : std::pair(-1.0, -1.0);
  };
  std::tie(e.rmse_m, e.max_m) = track_error(r.first_track);
  if (r.anchor_fixes > 0) std::tie(e.anchored_rmse_m, e.anchored_max_m) = track_error(r.poses.track);
  if (!r.refined.trajectory.empty()) {
    // At each refined pose, the true pose at or before it.
    double sum = 0, worst = 0;
    size_t j = 0;
    for (const mapping::RefinedPose& p : r.refined.trajectory) {
      while (j + 1 < truth.size() && truth[j + 1].stamp <= p.stamp) ++j;
      const double d = (p.map_from_base.translation() - truth[j].parent_from_child.translation().head<2>()).norm();
      sum += d * d;
      worst = std::max(worst, d);
    }
    e.refined_rmse_m = std::sqrt(sum / static_cast<double>(r.refined.trajectory.size()));
    e.refined_max_m = worst;
  }
  return e;
}

}  // namespace sws::scenarios
