#include "stack/mapping/map_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <tuple>

#include "stack/common/error.h"
#include "stack/mapping/anchors_file.h"
#include "stack/msgs/pose.h"

namespace sws::mapping {

namespace {
using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The route's trajectory: the refinement's xy and heading at each of its poses, with z, pitch
// and roll from the pose track at the same instants (the refinement is planar).
PoseTrack RouteTrack(const MapBuildResult& r, const RouteGenerationConfig& config) {
  if (config.trajectory == "poses" || r.refined.trajectory.empty()) return r.poses.track;
  std::vector<PoseSample> samples;
  samples.reserve(r.refined.trajectory.size());
  for (const RefinedPose& p : r.refined.trajectory) {
    PoseSample s = r.poses.track.At(p.stamp);
    s.stamp = p.stamp;
    s.state(0) = p.map_from_base.translation().x();
    s.state(1) = p.map_from_base.translation().y();
    s.state(3) = p.map_from_base.rotation();
    samples.push_back(s);
  }
  return PoseTrack(std::move(samples));
}
}  // namespace

MapBuildResult BuildMap(const io::Recording& log, const MapBuildConfig& config, const std::vector<Anchor>& anchors,
                        const MapBuildProgress& progress, std::vector<ClusterTrace>* trace,
                        const RouteAnnotations& annotations, const PoseTrack* given_poses) {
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
  if (given_poses) r.poses.track = *given_poses;
  r.stage_s["poses"] = Since(t0);

  r.first_track = r.poses.track;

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
  std::vector<std::vector<int>> members;
  r.v1 = BuildLandmarkMapV1(r.candidates, config.v1, &members);
  CheckAnchorIds(anchors, r.v1, "anchors");
  for (int pass = 0; config.anchor_pose_fixes && !anchors.empty() && pass < config.anchor_fix_passes; ++pass) {
    std::vector<PositionFix> fixes;
    for (const Anchor& a : TagAnchors(anchors, r.v1, config.refinement)) {
      const Landmark& l = r.v1[static_cast<size_t>(a.landmark_id)];
      for (int c : members[static_cast<size_t>(a.landmark_id)]) {
        const PoseSample& seen = r.candidates[static_cast<size_t>(c)].pose;
        fixes.push_back({seen.stamp, seen.state.head<2>() + (a.position_m - l.position_m),
                         Eigen::Matrix2d::Identity() * a.sigma_m * a.sigma_m});
      }
    }
    r.anchor_fixes = static_cast<int>(fixes.size());
    TrikePoseEstimate again = EstimateTrikePoses(log, r.geometry, config.poses, streams, fixes);
    // Move each candidate (and traced cluster) with the change of the pose it was seen from, and
    // rebuild v1.
    const auto change_of = [&](const PoseSample& seen, PoseSample& now) {
      now = again.track.At(seen.stamp);
      return Rigid3d(now.MapFromBase() * seen.MapFromBase().inverse());
    };
    for (LandmarkCandidate& c : r.candidates) {
      PoseSample now;
      const Rigid3d change = change_of(c.pose, now);
      c.centroid_m = change * c.centroid_m;
      c.sensor_xy = (change * Eigen::Vector3d(c.sensor_xy.x(), c.sensor_xy.y(), c.pose.state(2))).head<2>();
      c.pose = now;
    }
    if (trace) {
      for (ClusterTrace& c : *trace) {
        PoseSample now;
        c.centroid_m = change_of(c.pose, now) * c.centroid_m;
        c.pose = now;
      }
    }
    r.poses = std::move(again);
    r.v1 = BuildLandmarkMapV1(r.candidates, config.v1, &members);
  }
  r.stage_s["map_v1"] = Since(t0);
  report("refinement", 0.92);
  t0 = Clock::now();
  if (config.refinement_method == "smoother") {
    RearDetectionStats rear_stats;
    const std::vector<RearScan> rear = DetectRearPoles(log, r.geometry, r.poses.track, config.refinement, streams, &rear_stats);
    r.tagged_anchors = TagAnchors(anchors, r.v1, config.refinement);
    r.refined = SmoothMap(log, r.geometry, r.poses.track, r.candidates, members, r.v1, r.tagged_anchors, rear,
                          config.smoothing,
                          config.v1.correct_half_view_centroid, streams, &r.smoothing);
    r.refined.scans = rear_stats.scans;
    r.refined.detections = rear_stats.detections;
    r.refined.ground_rejected = rear_stats.ground_rejected;
    r.refined.moving_rejected = rear_stats.moving_rejected;
    if (trace) r.refined.detections_on_v1 = PlaceRearDetections(rear, r.poses.track, r.geometry.BaseFromSensor(streams.lidar_rear));
  } else {
    r.tagged_anchors = TagAnchors(anchors, r.v1, config.refinement);
    r.refined = RefineMap(log, r.geometry, r.poses.track, r.v1, r.tagged_anchors, config.refinement, streams, trace != nullptr);
    r.refined.anchors = static_cast<int>(anchors.size());  // RefineMap saw only the tagged ones
  }
  r.v2 = RemoveFenceRows(r.refined.v2, config.fence_rows, &r.fence_rejected);
  if (config.refinement_method == "smoother") {
    MapQualityEvidence evidence = r.refined.quality_evidence;
    for (const Anchor& a : anchors) {  // the ones TagAnchors found no landmark for
      const bool tagged = std::any_of(r.tagged_anchors.begin(), r.tagged_anchors.end(), [&](const Anchor& t) { return t.name == a.name; });
      if (!tagged) evidence.anchors.push_back({a.name, a.position_m, a.sigma_m, false, 0.0});
    }
    r.quality = AssessMapQuality(evidence, config.quality);
  }
  r.refinement = config.refinement_method;
  r.stage_s["refinement"] = Since(t0);
  report("route", 0.99);
  t0 = Clock::now();
  r.route = GenerateRoute(RouteTrack(r, config.route), config.route, annotations);
  r.stage_s["route"] = Since(t0);
  report("done", 1.0);
  return r;
}

}  // namespace sws::mapping
