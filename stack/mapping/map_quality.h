// The map build's self-check: whether a map is to be trusted, judged without ground truth from
// what the smoother (map_smoothing.h) ends with: the anchors' residuals after refinement, the
// consistency of the side lidars' repeated sightings of each pole, and the lap's closure (the
// rear lidar's first detections, which see the poles mapped at the end of a loop). `sws map
// build` writes it to map.json's `quality` block and warns when the map is not to be trusted
// (docs/map-files.md).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/geojson.h"

namespace sws::mapping {

struct MapQualityConfig {
  // An anchor this many of its sigmas (per axis) from its landmark was clicked on another pole,
  // or the map is bent away from it. An anchor the refinement left untagged is measured to the
  // nearest landmark it could tag (a tree or lamp post: signature and height at least
  // anchor_min_signature_m and anchor_min_height_m) within anchor_search_radius_m.
  double anchor_max_sigmas = 4.0;
  // The anchors' residuals over their sigmas, RMS per axis: about 1 for a map that fits its
  // anchors as well as their clicks allow.
  double anchor_max_rms_sigmas = 1.5;
  double anchor_search_radius_m = 4.0;
  double anchor_min_signature_m = 0.07;
  double anchor_min_height_m = 1.7;
  // The side lidars' sightings of a pole, at the refined poses: their 95th percentile distance
  // from it (repeated sightings from poses that disagree scatter; 0.03-0.04 m on the lehigh_loop
  // laps, 0.13 m on a short drive of the tiny world whose map is 0.05 m off).
  double sighting_max_p95_m = 0.25;
  // Lap closure: when the drive ends within closure_radius_m of where it started, the poles the
  // side lidars saw in its last closure_end_window_s that stand behind it (within
  // closure_range_m and closure_half_angle_rad of straight back, the rear lidar's view) in its
  // first closure_start_window_s, and are thick enough for the rear lidar to see there
  // (signature at least closure_min_signature_m: 4 returns 5 cm apart at 6 m) and as thick there
  // as the signature says (at least closure_min_height_m tall, trees and lamp posts: a parking
  // meter's 0.12 m signature is its head, the rear lidar's plane cuts its 4-5 cm post), must be
  // seen again then (by the rear lidar, or the side lidars): at least closure_min_share of them,
  // when there are closure_min_poles.
  double closure_radius_m = 20.0;
  double closure_range_m = 6.0;
  double closure_min_signature_m = 0.08;
  double closure_min_height_m = 1.7;
  double closure_half_angle_rad = 1.0;
  double closure_start_window_s = 30.0;
  double closure_end_window_s = 60.0;
  int closure_min_poles = 2;
  double closure_min_share = 0.5;

  template <class A>
  void Visit(A& a) {
    a("anchor_max_sigmas", anchor_max_sigmas, {0.0, 1000.0});
    a("anchor_max_rms_sigmas", anchor_max_rms_sigmas, {0.0, 1000.0});
    a("anchor_search_radius_m", anchor_search_radius_m, {0.0, 1000.0});
    a("anchor_min_signature_m", anchor_min_signature_m, {0.0, 10.0});
    a("anchor_min_height_m", anchor_min_height_m, {0.0, 100.0});
    a("sighting_max_p95_m", sighting_max_p95_m, {0.0, 100.0});
    a("closure_radius_m", closure_radius_m, {0.0, 10000.0});
    a("closure_range_m", closure_range_m, {0.0, 1000.0});
    a("closure_min_signature_m", closure_min_signature_m, {0.0, 10.0});
    a("closure_min_height_m", closure_min_height_m, {0.0, 100.0});
    a("closure_half_angle_rad", closure_half_angle_rad, {0.0, 3.1416});
    a("closure_start_window_s", closure_start_window_s, {0.0, 100000.0});
    a("closure_end_window_s", closure_end_window_s, {0.0, 100000.0});
    a("closure_min_poles", closure_min_poles, {1, 100000});
    a("closure_min_share", closure_min_share, {0.0, 1.0});
  }
};

// What the refinement ends with, for the check (times in seconds from the drive's start).
struct MapQualityEvidence {
  struct AnchorResidual {
    std::string name;
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    double sigma_m = 0.3;
    bool tagged = false;     // pinned a landmark in the refinement
    double residual_m = 0.0; // that landmark's distance from it (tagged only)
  };
  struct RefinedLandmark {
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    double signature_m = 0.0, height_m = 0.0;
    double first_seen_s = 0.0, last_seen_s = 0.0;  // by the side lidars
    double first_rear_s = -1.0;                    // first rear-lidar detection of it; -1: none
  };
  std::vector<AnchorResidual> anchors;
  std::vector<RefinedLandmark> landmarks;
  std::vector<double> sighting_residuals_m;  // each side sighting's distance from its landmark
  std::vector<std::pair<double, Rigid2d>> poses;  // the refined trajectory: time, map_from_base

};

struct MapQuality {
  bool assessed = false;  // false: the refinement gave no evidence (refinement ekf_slam)
  bool trusted = true;
  std::vector<std::string> warnings;  // why not, one sentence each
  int anchors = 0, anchors_tagged = 0;
  double anchor_rms_sigmas = 0.0, anchor_max_residual_m = 0.0;
  // What the anchors' clicks leave of the map's registration: 1 / sqrt(sum 1 / sigma^2) over the
  // tagged ones, per axis (m). A map cannot be registered better than its anchors.
  double registration_sigma_m = 0.0;
  std::string worst_anchor;
  double sighting_rms_m = 0.0, sighting_p95_m = 0.0;
  bool closure_checked = false;
  int closure_poles = 0, closure_seen = 0;

  io::Json ToJson() const;
};

MapQuality AssessMapQuality(const MapQualityEvidence& evidence, const MapQualityConfig& config);

}  // namespace sws::mapping
