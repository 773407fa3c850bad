// Poles in one 2D lidar scan (paper section 4.3, the trike's rear lidar): clusters of
// neighbouring points, a robust circle fit per cluster, and gates on the fit; each accepted pole
// is the circle's centre as [range, bearing, radius] in the sensor frame. The defaults are the
// paper's; ScanPoleDetectorConfig::CarPark() is tuned for thin poles seen with 0.5 deg beams (the
// ACFR Car Park: 6 cm poles, so one to four points each), with edge, extent and line checks.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "stack/common/config.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/pole_detections.h"
#include "stack/perception/circle_fit.h"

namespace sws::perception {

struct ScanPoleDetectorConfig {
  // Clustering: consecutive returns within this distance of each other form a cluster (paper: 10 cm).
  double max_neighbour_distance_m = 0.10;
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

  // Edge check: the beam next to each end of the cluster must be at least this much farther (or a
  // no-return), so the cluster stands free and its ends are its own, not an occluder's; 0: off.
  double edge_jump_m = 0.0;
  // Straight-segment rejection: a cluster of at least line_min_points points spanning at least
  // line_min_extent_m whose points lie within line_max_rms_m (rms) of a line is rejected; 0: off.
  int line_min_points = 0;
  double line_min_extent_m = 0.05;
  double line_max_rms_m = 0.005;

  // Thin poles (a few cm) seen at 0.5 deg from 1 to 30 m: two or more points per pole (three
  // nearer than 6 m), a free stand in front of the background, at most 25 cm wide.
  static ScanPoleDetectorConfig CarPark();
  // CarPark with at least three points at every range: fewer, surer poles.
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
    a("max_extent_m", max_extent_m, {0.0, 100.0});
    a("circle", circle);
    a("min_circle_points", min_circle_points, {3, 100000});
    a("min_inlier_fraction", min_inlier_fraction, {0.0, 1.0});
    a("max_radius_m", max_radius_m, {0.0, 100.0});
    a("min_radius_m", min_radius_m, {0.0, 100.0});
    a("require_centre_behind", require_centre_behind);
    a("assumed_radius_m", assumed_radius_m, {0.0, 10.0});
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

class ScanPoleDetector {
 public:
  explicit ScanPoleDetector(const ScanPoleDetectorConfig& config = {});

  // Poles in the scan, in beam order; stamp and frame_id are the scan's.
  msgs::PoleDetections Detect(const msgs::LaserScan& scan) const;
  // The clustering step alone (before any gate but min_points).
  std::vector<ScanCluster> Cluster(const msgs::LaserScan& scan) const;

  const ScanPoleDetectorConfig& config() const { return config_; }

 private:
  bool InRange(const msgs::LaserScan& scan, int beam) const;
  bool EdgesFree(const msgs::LaserScan& scan, const ScanCluster& c) const;
  ScanPoleDetectorConfig config_;
};

}  // namespace sws::perception
