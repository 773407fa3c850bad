// Map refinement by smoothing (a design change from the paper's EKF SLAM of section 4.3, kept as
// refinement "ekf_slam"): the same measurements, encoder odometry, GPS, the anchors and the
// rear lidar's poles, and also the side lidars' sightings that made M_v1, go into one sparse
// least-squares problem over the whole trajectory and every landmark (PoseLandmarkGraph). A
// filter uses each measurement once, at its time, and cannot correct the poses before an anchor
// with it; a smoother does, and re-associates the rear detections with the refined estimate.
// The result is M_v2 (v1's landmarks at their smoothed positions, with marginal covariances)
// and the refined trajectory the route network is built from.
#pragma once

#include <vector>

#include "stack/io/recording.h"
#include "stack/mapping/landmark.h"
#include "stack/mapping/landmark_segmentation.h"
#include "stack/mapping/map_refinement.h"
#include "stack/mapping/pose_track.h"
#include "stack/mapping/trike_log.h"
#include "stack/mapping/trike_pose_estimation.h"

namespace sws::mapping {

struct MapSmoothingConfig {
  // The odometry between keyframes: gyrodometry (the encoders' heading but where a wheel
  // slips, the gyro's; WheelGyroOdometry) or, false, the encoders alone.
  bool gyrodometry = true;
  double keyframe_interval_s = 0.25;  // a pose variable every this often; measurements between
                                      // keyframes are moved onto the nearest by the odometry
  // Encoder odometry noise between keyframes (per metre travelled, per radian turned).
  // At the level of the simulated trike's encoders, measured against ground truth on the
  // lehigh_loop seed-1 lap (relative motion over 5, 25 and 100 m: 2, 5 and 20 mm sd along and
  // 0.4, 0.55 and 0.8 mrad in yaw; seed 4: 1.8 mrad per 100 m, one corner turn 5.7 mrad). Looser values let the 0.3 m
  // noise of the anchors bend the map between corners; the smoother is only as good as this model.
  double linear_sigma_per_m = 0.001;
  double lateral_sigma_per_m = 0.001;
  double angular_sigma_per_m = 0.00015;
  double angular_sigma_per_rad = 0.001;
  // GPS: the receiver's covariance times this squared (its errors are correlated over tens of
  // seconds under multipath; see TrikePoseEstimationConfig::gps_sigma_scale).
  double gps_sigma_scale = 30.0;
  double side_sigma_m = 0.05;  // side-lidar sighting of a pole (centroid after the half-view correction)
  double rear_sigma_m = 0.05;  // rear-lidar circle centre
  bool one_rear_scan_per_keyframe = true;
  double huber_k = 3.0;        // whitened residual where lidar observations stop pulling harder
  // A rear detection belongs to the nearest landmark within this distance (m) at the current
  // estimate; re-associated after each solve. It must reach across the gap between the two ends
  // of a loop before the smoothing has closed it (0.5-0.9 m): the rear lidar at the start of
  // the drive sees the corner poles the side lidars mapped at its end. On lehigh_loop seeds 3
  // and 5 the v2 mean error is 0.19 and 0.18 m with 0.5 m, 0.116 and 0.110 m with 0.65-1.0 m.
  double association_radius_m = 0.8;
  int association_passes = 3;
  // The rear detections are associated from this pass on, at an estimate that the side
  // sightings, the anchors and the odometry have already settled (0: from the first pass, at
  // M_v1's track). The track is a filter's: before its first anchor fix it can be metres off,
  // and the rear detections associated there, each 5 cm sure, held the start of the drive
  // there against every anchor.
  int rear_from_pass = 1;
  // Between passes, landmarks closer than merge_radius_m (m) whose signatures differ by at most
  // merge_signature_m are merged (true poles stand at least 0.46 m apart in the generated worlds).
  double merge_radius_m = 0.3;
  double merge_signature_m = 0.1;
  // Anchors are priors with a Huber weight (a mistagged or badly clicked anchor pulls with a
  // bounded force), and are tagged again between passes to the nearest landmark within
  // anchor_retag_radius_m whose signature and height are at least anchor_min_signature_m and
  // anchor_min_height_m (trees and lamp posts, as in MapRefinementConfig).
  double anchor_huber_k = 2.5;
  double anchor_retag_radius_m = 1.0;
  double anchor_min_signature_m = 0.07;
  double anchor_min_height_m = 1.7;
  int max_iterations = 30;
  // Side-rear consistency (the fix for transient objects): a landmark whose cluster
  // reaches rear_confirmation_margin_m above the rear lidar's scan plane needs at least
  // rear_confirmations rear detections associated with it.
  bool require_rear_confirmation = true;
  int rear_confirmations = 1;
  double rear_confirmation_margin_m = 0.2;

  template <class A>
  void Visit(A& a) {
    a("gyrodometry", gyrodometry);
    a("keyframe_interval_s", keyframe_interval_s, {0.01, 10.0});
    a("linear_sigma_per_m", linear_sigma_per_m, {1e-6, 1.0});
    a("lateral_sigma_per_m", lateral_sigma_per_m, {1e-6, 1.0});
    a("angular_sigma_per_m", angular_sigma_per_m, {1e-6, 1.0});
    a("angular_sigma_per_rad", angular_sigma_per_rad, {1e-6, 1.0});
    a("gps_sigma_scale", gps_sigma_scale, {0.01, 1e6});
    a("side_sigma_m", side_sigma_m, {1e-4, 10.0});
    a("rear_sigma_m", rear_sigma_m, {1e-4, 10.0});
    a("one_rear_scan_per_keyframe", one_rear_scan_per_keyframe);
    a("huber_k", huber_k, {0.0, 100.0});
    a("association_radius_m", association_radius_m, {0.0, 10.0});
    a("association_passes", association_passes, {1, 20});
    a("rear_from_pass", rear_from_pass, {0, 19});
    a("merge_radius_m", merge_radius_m, {0.0, 10.0});
    a("merge_signature_m", merge_signature_m, {0.0, 10.0});
    a("anchor_huber_k", anchor_huber_k, {0.0, 100.0});
    a("anchor_retag_radius_m", anchor_retag_radius_m, {0.0, 100.0});
    a("anchor_min_signature_m", anchor_min_signature_m, {0.0, 10.0});
    a("anchor_min_height_m", anchor_min_height_m, {0.0, 100.0});
    a("max_iterations", max_iterations, {1, 1000});
    a("require_rear_confirmation", require_rear_confirmation);
    a("rear_confirmations", rear_confirmations, {0, 100000});
    a("rear_confirmation_margin_m", rear_confirmation_margin_m, {-10.0, 10.0});
  }
};

struct MapSmoothingStats {
  int keyframes = 0, gps_fixes = 0, side_observations = 0, rear_observations = 0, anchor_priors = 0;
  int rear_unassociated = 0;  // static rear detections near no landmark (last pass)
  int merged = 0;             // landmarks merged into another
  int unconfirmed = 0;        // dropped: taller than the rear scan plane, never seen by the rear lidar
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0;
  io::Json ToJson() const;  // map.json's "smoothing_stats"
};

// track: the poses M_v1 was built with (initial guess and pitch for the odometry's ground
// projection). members: per v1 landmark, the candidates fused into it (BuildLandmarkMapV1).
// anchors: tagged (TagAnchors), each naming a v1 landmark id. rear: DetectRearPoles on track.
MapRefinementResult SmoothMap(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& track,
                              const std::vector<LandmarkCandidate>& candidates,
                              const std::vector<std::vector<int>>& members, const LandmarkMap& v1,
                              const std::vector<Anchor>& anchors, const std::vector<RearScan>& rear,
                              const MapSmoothingConfig& config, bool correct_half_view_centroid,
                              const TrikeStreams& streams, MapSmoothingStats* stats);

}  // namespace sws::mapping
