// The whole server-side pipeline of paper section 4 on one trike log: pose estimation (4.2.1),
// landmark segmentation on both side lidars (4.2.2), landmark map v1 (4.2.3), refinement (4.3)
// and the route network (4.4), with the wall time of each stage.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "stack/io/recording.h"
#include "stack/mapping/fence_rows.h"
#include "stack/mapping/landmark_map_v1.h"
#include "stack/mapping/landmark_segmentation.h"
#include "stack/mapping/map_quality.h"
#include "stack/mapping/map_refinement.h"
#include "stack/mapping/map_smoothing.h"
#include "stack/mapping/route_generation.h"
#include "stack/mapping/trike_pose_estimation.h"

namespace sws::mapping {

struct MapBuildConfig {
  // "ekf": the trike pose EKF (Eq. 1-8). "ground_truth": the log's ground_truth stream, a
  // diagnostic that isolates segmentation from pose errors (simulated logs only); read by the
  // runner (sws map build), which hands BuildMap that track: the stack never reads ground truth.
  std::string pose_source = "ekf";
  TrikePoseEstimationConfig poses;
  LandmarkSegmentationConfig segmentation;
  LandmarkMapV1Config v1;
  MapRefinementConfig refinement;  // the rear-lidar detector, anchors' tagging and the EKF SLAM
  // M_v1 -> M_v2: "smoother" (MapSmoothingConfig: every measurement in one least-squares
  // problem) or "ekf_slam" (the paper's filter, section 4.3).
  std::string refinement_method = "smoother";
  MapSmoothingConfig smoothing;
  // Before the refinement, tagged anchors seen by the side lidars become position fixes of the
  // trike at those instants (sigma of the anchor), the poses are estimated again and v1 is
  // rebuilt: the GPS error, metres under multipath, no longer sets v1's error between corners.
  bool anchor_pose_fixes = true;
  int anchor_fix_passes = 2;  // tag, fix, rebuild v1; again on the better v1
  FenceRowConfig fence_rows;    // rows of thin posts are dropped from M_v2
  RouteGenerationConfig route;  // the route network (section 4.4)
  MapQualityConfig quality;     // the self-check (map_quality.h)

  template <class A>
  void Visit(A& a) {
    a("pose_source", pose_source, OneOf{{"ekf", "ground_truth"}});
    a("poses", poses);
    a("segmentation", segmentation);
    a("v1", v1);
    a("refinement", refinement);
    a("refinement_method", refinement_method, OneOf{{"smoother", "ekf_slam"}});
    a("smoothing", smoothing);
    a("anchor_pose_fixes", anchor_pose_fixes);
    a("anchor_fix_passes", anchor_fix_passes, {1, 10});
    a("fence_rows", fence_rows);
    a("route", route);
    a("quality", quality);
  }
};

struct MapBuildResult {
  TrikeGeometry geometry;
  TrikePoseEstimate poses;
  std::vector<LandmarkCandidate> candidates;
  SegmentationStats segmentation;
  LandmarkMap v1;
  int anchor_fixes = 0;  // position fixes from anchors in the second pose estimation
  int fence_rejected = 0;  // M_v2 landmarks dropped as fence posts (RemoveFenceRows)
  LandmarkMap v2;
  std::string refinement = "none";
  MapRefinementResult refined;
  RouteNetwork route;  // from the refined trajectory, with the annotations applied
  MapSmoothingStats smoothing;  // refinement "smoother" only
  // Each naming the v1 landmark TagAnchors chose; the smoother tags them again between its
  // passes, so v2 may pin an anchor to a neighbour of that landmark.
  std::vector<Anchor> tagged_anchors;
  MapQuality quality;  // the self-check, without ground truth
  std::map<std::string, double> stage_s;  // wall time per stage
  double log_duration_s = 0.0;
  PoseTrack first_track;  // the poses before the anchor fixes (poses.track is after them)
};

// progress(stage, fraction 0..1) is called now and then.
using MapBuildProgress = std::function<void(const std::string& stage, double fraction)>;

// trace: when set, receives every cluster of every window with its verdict. annotations: the
// operator's for the route network (InputError naming one that does not fit the drive).
// given_poses: a track to build on instead of the pose EKF's (pose_source ground_truth).
MapBuildResult BuildMap(const io::Recording& log, const MapBuildConfig& config, const std::vector<Anchor>& anchors,
                        const MapBuildProgress& progress = {}, std::vector<ClusterTrace>* trace = nullptr,
                        const RouteAnnotations& annotations = {}, const PoseTrack* given_poses = nullptr);

}  // namespace sws::mapping
