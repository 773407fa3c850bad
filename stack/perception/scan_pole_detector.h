// Poles in one 2D lidar scan (paper section 4.3, the trike's rear lidar): clusters of
// neighbouring points, a robust circle fit per cluster, and gates on the fit; each accepted pole
// is the circle's centre as [range, bearing, radius] in the sensor frame. The defaults are the
// paper's; ScanPoleDetectorConfig::CarPark() is for thin poles seen with 0.5 deg beams (the ACFR
// Car Park: 6 cm poles, two to six points each): range-jump clusters that stand free of their
// background, and a point count that must match what a pole of that radius gives at that range.
// ScanPoleConfirmer adds a temporal check over consecutive scans (odometry poses).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/pole_detections.h"
#include "stack/perception/circle_fit.h"

namespace sws::perception {

struct ScanPoleDetectorConfig {
  // Clustering: consecutive returns within this distance of each other form a cluster (paper: 10 cm).
  double max_neighbour_distance_m = 0.10;
  // When > 0, consecutive returns whose ranges differ by more than this also split a cluster (a
  // range-jump test, independent of the beam spacing, which grows with range); 0: off.
  double max_range_step_m = 0.0;
  // true: a no-return beam between two returns does not split a cluster.
  bool skip_no_returns = true;
  // Returns outside [min_range_m, max_range_m] are treated as no-returns.
  double min_range_m = 0.0;
  double max_range_m = 1000.0;
  int min_points = 4;         // smaller clusters are rejected (paper: 4)
  // Nearer than near_range_m (mean range of the cluster) a cluster needs near_min_points points
  // (a pole covers more beams up close); 0: off.
  double near_range_m = 0.0;
  int near_min_points = 4;
  int max_points = 0;         // larger clusters are rejected; 0: no limit
  // Range-scaled point count (on when pole_radius_m > 0): a pole of radius R at range r covers an
  // angular window of 2 atan(R / r) plus the beam's footprint, i.e. expected = (2 atan(R / r) +
  // beam_footprint_rad) / angle_increment beams; a cluster needs at least expected -
  // expected_points_slack points (and min_points). Thinner things (wires, sign posts, noise)
  // give fewer points than a pole of radius R at their range.
  double pole_radius_m = 0.0;
  double beam_footprint_rad = 0.0;
  double expected_points_slack = 1.0;
  double max_extent_m = 0.0;  // clusters whose first and last points are farther apart are rejected; 0: off

  // Circle fit (clusters with at least min_circle_points points) and its gates.
  CircleFitConfig circle;
  int min_circle_points = 3;
  double min_inlier_fraction = 0.9;  // paper: 90 %
  double max_radius_m = 0.4;         // paper: 40 cm
  double min_radius_m = 0.0;
  // Reject fits whose centre is nearer the sensor than the cluster's nearest point (a concave
  // arc: an inside corner, not a pole).
  bool require_centre_behind = false;
  // Clusters with fewer than min_circle_points points (when min_points allows them): the centre
  // is the points' mean pushed back by this radius along the ray; radius reported unknown (-1).
  double assumed_radius_m = 0.0;
  // true: for those clusters, take the nearest return's range (the beam that meets the pole face
  // on; the beams at the footprint's edges graze its flanks and read long) along the mean bearing,
  // instead of the mean point, before pushing back by assumed_radius_m.
  bool centre_from_nearest = false;

  // Edge check: the beam next to each end of the cluster must be at least this much farther (or a
  // no-return), so the cluster stands free and its ends are its own, not an occluder's; 0: off.
  double edge_jump_m = 0.0;
  // Straight-segment rejection: a cluster of at least line_min_points points spanning at least
  // line_min_extent_m whose points lie within line_max_rms_m (rms) of a line is rejected; 0: off.
  int line_min_points = 0;
  double line_min_extent_m = 0.05;
  double line_max_rms_m = 0.005;

  // The ACFR Car Park's 6 cm poles seen by the SICK (0.5 deg beams, about 1 deg footprint), 1 to
  // 16 m: range-jump clusters (20 cm) standing 20 cm in front of both neighbours (or of a
  // no-return), at most 30 cm wide, with at least the expected point count less one beam.
  static ScanPoleDetectorConfig CarPark();
  // CarPark with the full expected point count (no slack): fewer, surer poles.
  static ScanPoleDetectorConfig CarParkStrict();

  template <class A>
  void Visit(A& a) {
    a("max_neighbour_distance_m", max_neighbour_distance_m, {0.001, 10.0});
    a("skip_no_returns", skip_no_returns);
    a("min_range_m", min_range_m, {0.0, 1000.0});
    a("max_range_m", max_range_m, {0.0, 1000.0});
    a("min_points", min_points, {1, 10000});
    a("near_range_m", near_range_m, {0.0, 1000.0});
    a("near_min_points", near_min_points, {1, 10000});
    a("max_points", max_points, {0, 100000});
    a("max_range_step_m", max_range_step_m, {0.0, 100.0});
    a("pole_radius_m", pole_radius_m, {0.0, 10.0});
    a("beam_footprint_rad", beam_footprint_rad, {0.0, 1.0});
    a("expected_points_slack", expected_points_slack, {-100.0, 100.0});
    a("max_extent_m", max_extent_m, {0.0, 100.0});
    a("circle", circle);
    a("min_circle_points", min_circle_points, {3, 100000});
    a("min_inlier_fraction", min_inlier_fraction, {0.0, 1.0});
    a("max_radius_m", max_radius_m, {0.0, 100.0});
    a("min_radius_m", min_radius_m, {0.0, 100.0});
    a("require_centre_behind", require_centre_behind);
    a("assumed_radius_m", assumed_radius_m, {0.0, 10.0});
    a("centre_from_nearest", centre_from_nearest);
    a("edge_jump_m", edge_jump_m, {0.0, 100.0});
    a("line_min_points", line_min_points, {0, 100000});
    a("line_min_extent_m", line_min_extent_m, {0.0, 100.0});
    a("line_max_rms_m", line_max_rms_m, {0.0, 10.0});
  }
};

// A cluster of consecutive beams, for inspection and tests.
struct ScanCluster {
  int first_beam = 0;  // index of the first and last return in the cluster
  int last_beam = 0;
  std::vector<Eigen::Vector2d> points_m;  // in the sensor frame
};

// A cluster that passed every gate but, perhaps, the point count (min_points, near_min_points and
// the range-scaled count): `strong` when it passed those too.
struct ScanPoleCandidate {
  msgs::PoleDetection detection;
  int points = 0;
  double expected_points = 0.0;  // from pole_radius_m and beam_footprint_rad; 0 when off
  bool strong = false;
};

class ScanPoleDetector {
 public:
  explicit ScanPoleDetector(const ScanPoleDetectorConfig& config = {});

  // Poles in the scan, in beam order; stamp and frame_id are the scan's.
  msgs::PoleDetections Detect(const msgs::LaserScan& scan) const;
  // Every cluster of at least min_candidate_points points that passes the gates other than the
  // point count, in beam order; Detect() returns the strong ones.
  std::vector<ScanPoleCandidate> Candidates(const msgs::LaserScan& scan, int min_candidate_points = 1) const;
  // The clustering step alone (before any gate but min_points).
  std::vector<ScanCluster> Cluster(const msgs::LaserScan& scan) const;
  // The range-scaled expected point count of a pole at `range_m` (0 when pole_radius_m is 0).
  double ExpectedPoints(double range_m, double angle_increment_rad) const;

  const ScanPoleDetectorConfig& config() const { return config_; }

 private:
  std::vector<ScanCluster> Cluster(const msgs::LaserScan& scan, int min_points) const;
  bool InRange(const msgs::LaserScan& scan, int beam) const;
  bool EdgesFree(const msgs::LaserScan& scan, const ScanCluster& c) const;
  ScanPoleDetectorConfig config_;
};

// Temporal confirmation over consecutive scans: strong detections are taken as they are; a weak
// candidate (every gate passed but the point count, at least weak_min_points points) is taken
// when a strong detection of one of the previous history_scans scans lies within
// confirm_radius_m of it, both placed with the odometry (a pole stands still, and a thin pole
// drops beams from scan to scan). Causal: uses only past scans.
struct ScanPoleConfirmerConfig {
  ScanPoleDetectorConfig detector;
  int weak_min_points = 1;
  // Weak candidates also need at least expected - weak_points_slack points (when the detector's
  // pole_radius_m is set); a large value: no such limit.
  double weak_points_slack = 100.0;
  int history_scans = 5;          // about 1 s at the Car Park's 4.7 Hz
  double confirm_radius_m = 0.3;  // odometry drift over the history plus the detection scatter

  // CarPark() detections; weak candidates of any point count, confirmed over five scans.
  static ScanPoleConfirmerConfig CarPark();
  // CarParkStrict() detections; weak candidates lacking at most two expected beams, five scans.
  static ScanPoleConfirmerConfig CarParkStrict();

  template <class A>
  void Visit(A& a) {
    a("detector", detector);
    a("weak_min_points", weak_min_points, {1, 10000});
    a("weak_points_slack", weak_points_slack, {-100.0, 100.0});
    a("history_scans", history_scans, {0, 10000});
    a("confirm_radius_m", confirm_radius_m, {0.0, 100.0});
  }
};

class ScanPoleConfirmer {
 public:
  explicit ScanPoleConfirmer(const ScanPoleConfirmerConfig& config = {});

  // The confirmed poles of `scan` (sensor frame, beam order); odom_from_sensor is the sensor's
  // pose at the scan in any fixed frame (odometry). Scans must come in time order.
  msgs::PoleDetections Update(const msgs::LaserScan& scan, const Rigid2d& odom_from_sensor);
  void Reset() { history_.clear(); }

  const ScanPoleConfirmerConfig& config() const { return config_; }

 private:
  ScanPoleConfirmerConfig config_;
  ScanPoleDetector detector_;
  std::deque<std::vector<Eigen::Vector2d>> history_;  // strong detections per past scan, odometry frame
};

}  // namespace sws::perception
