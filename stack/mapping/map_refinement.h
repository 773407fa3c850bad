// Map refinement (paper section 4.3): EKF SLAM on the rear lidar's poles, driven by the encoder
// odometry, with M_v1 as the prior map and the anchors (satellite-tagged landmarks) as known
// correspondences. The result is M_v2 and the refined trajectory the route network is built from.
#pragma once

#include <vector>

#include "stack/io/recording.h"
#include "stack/mapping/ekf_slam.h"
#include "stack/mapping/map_quality.h"
#include "stack/mapping/landmark.h"
#include "stack/mapping/pose_track.h"
#include "stack/mapping/trike_log.h"
#include "stack/perception/scan_pole_detector.h"

namespace sws::mapping {

struct MapRefinementConfig {
  EkfSlamConfig slam;
  perception::ScanPoleDetectorConfig detector;  // the paper's rear-lidar detector
  // The paper captures poles to about 8 m (section 4.3). Farther detections tie poses farther
  // apart: at 15 m the v2 mean error on lehigh_loop falls from 0.16-0.21 m to 0.11-0.19 m. The
  // detector's four-point minimum ends it there (no detections beyond 15 m at 0.5 deg beams).
  double max_range_m = 15.0;
  // Where the grade changes the rear scan plane meets the sidewalk behind the trike, and short
  // straight clusters of ground returns fit small circles; they stay at a fixed distance behind
  // the trike and would drag the filter back. A detection lower than this above the trike's own
  // past path (its tracked z, Eq. 1) is ground, not a pole.
  double min_height_above_path_m = 0.3;
  // Only static things are landmarks: a detection is used when one from between
  // static_min_age_s and static_max_age_s earlier lies within static_radius_m of it in the map
  // (placed with the v1 trajectory). Walking people's legs move on and fail it.
  double static_radius_m = 0.15;
  double static_min_age_s = 0.3;
  double static_max_age_s = 1.5;
  // Encoder odometry noise of the SLAM's motion model (per metre travelled, per radian turned).
  double linear_sigma_per_m = 0.01;
  double angular_sigma_per_m = 0.002;
  double angular_sigma_per_rad = 0.02;
  // Keep M_v1 aligned with the filter (EkfSlam::SetPriorFrame) as anchors move the filter off
  // the GPS-registered v1 trajectory. Off by default: with slam.moved_keeps_prior, v1's own
  // positions are what keeps the filter registered between anchors.
  bool track_prior_frame = false;
  // Anchors without a landmark_id are tagged to a v1 landmark within this distance, choosing
  // among the candidates the one whose offset agrees with the other anchors' (see TagAnchors).
  double anchor_search_radius_m = 8.0;
  double anchor_offset_agreement_m = 1.0;
  // Anchors are poles one can click on a satellite image, trees and lamp posts: v1 landmarks
  // thinner (signs) or lower (meters, whose heads are as wide as a tree; hydrants) are not
  // candidates. The side scans reach 1.9 m over the ground; trees and lamp posts are taller.
  double anchor_min_signature_m = 0.07;
  double anchor_min_height_m = 1.7;
  double anchor_neighbour_scale_m = 150.0;
  // v1 landmarks the rear lidar never confirmed keep their v1 shape, shifted by the mean v2-v1
  // offset of the refined landmarks within this radius.
  double unrefined_offset_radius_m = 40.0;
  bool keep_unrefined = true;

  template <class A>
  void Visit(A& a) {
    a("slam", slam);
    a("detector", detector);
    a("max_range_m", max_range_m, {0.5, 100.0});
    a("min_height_above_path_m", min_height_above_path_m, {-10.0, 10.0});
    a("static_radius_m", static_radius_m, {0.0, 10.0});
    a("static_min_age_s", static_min_age_s, {0.0, 100.0});
    a("static_max_age_s", static_max_age_s, {0.0, 100.0});
    a("linear_sigma_per_m", linear_sigma_per_m, {0.0, 1.0});
    a("angular_sigma_per_m", angular_sigma_per_m, {0.0, 1.0});
    a("angular_sigma_per_rad", angular_sigma_per_rad, {0.0, 1.0});
    a("track_prior_frame", track_prior_frame);
    a("anchor_search_radius_m", anchor_search_radius_m, {0.0, 100.0});
    a("anchor_offset_agreement_m", anchor_offset_agreement_m, {0.0, 100.0});
    a("anchor_min_signature_m", anchor_min_signature_m, {0.0, 10.0});
    a("anchor_min_height_m", anchor_min_height_m, {0.0, 100.0});
    a("anchor_neighbour_scale_m", anchor_neighbour_scale_m, {1.0, 1e6});
    a("unrefined_offset_radius_m", unrefined_offset_radius_m, {0.0, 1e6});
    a("keep_unrefined", keep_unrefined);
  }
};

struct RefinedPose {
  Time stamp;
  Rigid2d map_from_base;
};

struct MapRefinementResult {
  LandmarkMap v2;
  std::vector<RefinedPose> trajectory;  // the filter's pose at each rear scan
  int scans = 0, detections = 0, ground_rejected = 0, moving_rejected = 0;
  EkfSlamUpdateStats outcomes;          // summed over all updates
  int refined = 0, unrefined = 0;       // v2 landmarks from the SLAM / kept from v1
  int anchors = 0, anchors_tagged = 0, anchors_used = 0;
  // With a trace: every rear-lidar detection placed in the map with the v1 pose.
  std::vector<Eigen::Vector2d> detections_on_v1;
  // For the self-check (refinement "smoother" only; empty from the EKF SLAM).
  MapQualityEvidence quality_evidence;
  io::Json StatsJson() const;  // map.json's "refinement_stats"
};

// The rear lidar's pole detections of one scan that passed the ground and static-object tests
// (MapRefinementConfig), in the sensor frame.
struct RearScan {
  Time stamp;
  std::vector<Observation> detections;
};
struct RearDetectionStats {
  int scans = 0, detections = 0, ground_rejected = 0, moving_rejected = 0;
};
// Every rear scan within the track's time span, in time order (scans without detections too).
std::vector<RearScan> DetectRearPoles(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& track,
                                      const MapRefinementConfig& config, const TrikeStreams& streams,
                                      RearDetectionStats* stats);

// Every detection of `scans` in the map frame, placed with the track's planar pose (for
// `sws map build --trace`).
std::vector<Eigen::Vector2d> PlaceRearDetections(const std::vector<RearScan>& scans, const PoseTrack& track,
                                                 const Rigid3d& base_from_sensor);

// Tags each anchor without a landmark_id to a v1 landmark: among the v1 landmarks within the
// search radius, the one whose offset (anchor - landmark) agrees best with the offsets other
// anchors can have, weighted by their distance (v1's error is a slowly varying GPS error, so
// nearby anchors see similar offsets). Anchors with no candidate are dropped.
std::vector<Anchor> TagAnchors(const std::vector<Anchor>& anchors, const LandmarkMap& v1, const MapRefinementConfig& config);

MapRefinementResult RefineMap(const io::Recording& log, const TrikeGeometry& geometry, const PoseTrack& v1_track,
                              const LandmarkMap& v1, const std::vector<Anchor>& anchors,
                              const MapRefinementConfig& config, const TrikeStreams& streams = {}, bool trace = false);

}  // namespace sws::mapping
