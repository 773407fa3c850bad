#include "stack/mapping/map_builder.h"

#include <chrono>
#include <cmath>

#include "stack/common/error.h"
#include "stack/msgs/pose.h"

namespace sws::mapping {

namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

MapBuildResult BuildMap(const io::LogReader& log, const MapBuildConfig& config, const MapBuildProgress& progress,
                        std::vector<ClusterTrace>* trace) {
  const TrikeStreams streams;
  MapBuildResult r;
  r.log_duration_s = log.duration().seconds();
  auto report = [&](const std::string& stage, double f) {
    if (progress) progress(stage, f);
  };

  auto t0 = Clock::now();
  report("poses", 0.0);
  r.geometry = ReadTrikeGeometry(log, streams);
  r.poses = EstimateTrikePoses(log, r.geometry, config.poses, streams);
  if (config.pose_source == "ground_truth") {
    if (!log.FindStream(streams.ground_truth))
      throw InputError(log.path().string() + ": pose_source ground_truth, but the log has no '" + streams.ground_truth + "' stream");
    std::vector<PoseSample> samples;
    for (const msgs::PoseStamped& p : log.Read<msgs::PoseStamped>(streams.ground_truth)) {
      PoseSample s;
      s.stamp = p.stamp;
      const Eigen::Vector2d yaw_pitch = YawPitch(p.parent_from_child.rotation());
      s.state << p.parent_from_child.translation(), yaw_pitch(0), yaw_pitch(1);
      s.covariance = TrikePoseEkf::Covariance::Identity() * 1e-6;
      s.roll_rad = Roll(p.parent_from_child.rotation());
      samples.push_back(s);
    }
    r.poses.track = PoseTrack(std::move(samples));
  }
  r.stage_s["poses"] = Since(t0);

  if (const io::StreamInfo* gt = log.FindStream(streams.ground_truth); gt && gt->count > 0) {
    double sum = 0, worst = 0;
    int n = 0;
    for (const msgs::PoseStamped& p : log.Read<msgs::PoseStamped>(streams.ground_truth)) {
      if (!r.poses.track.Covers(p.stamp)) continue;
      const double e = (r.poses.track.At(p.stamp).state.head<2>() - p.parent_from_child.translation().head<2>()).norm();
      sum += e * e;
      worst = std::max(worst, e);
      ++n;
    }
    if (n > 0) {
      r.pose_rmse_m = std::sqrt(sum / n);
      r.pose_max_error_m = worst;
    }
  }

  int done = 0;
  for (const std::string& lidar : {streams.lidar_left, streams.lidar_right}) {
    report("segmentation " + lidar, 0.1 + 0.4 * done++);
    t0 = Clock::now();
    SegmentationStats stats;
    stats.trace = trace;
    std::vector<LandmarkCandidate> found = SegmentLandmarks(log, lidar, r.poses.track, r.geometry, config.segmentation, stats);
    r.candidates.insert(r.candidates.end(), found.begin(), found.end());
    r.segmentation.Add(stats);
    r.stage_s["segmentation"] += Since(t0);
  }
  report("map v1", 0.9);
  t0 = Clock::now();
  r.v1 = BuildLandmarkMapV1(r.candidates, config.v1);
  r.stage_s["map_v1"] = Since(t0);
  r.v2 = r.v1;  // refinement (section 4.3) replaces this
  report("done", 1.0);
  return r;
}

}  // namespace sws::mapping
