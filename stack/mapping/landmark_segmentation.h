// Landmark segmentation from the side-facing lidars (paper section 4.2.2): the vertical scans
// are registered with the pose track into the map frame and aggregated in sliding windows of n
// scans, each starting at the middle scan of the previous one. Per window: RANSAC ground removal,
// Euclidean clustering at 10 cm, merging of clusters whose xy centroids lie within 20 cm, and the
// pole gates. Two fixes for the paper's false positives: a cluster that touches the first or last
// scans of its window is not accepted there (a facade corner seen only at the window's leading
// edge looks like a pole; a real pole reappears inside the next window), and people-shaped
// clusters are rejected by the gates. Duplicates from overlapping windows are removed.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "stack/io/geojson.h"
#include "stack/io/recording.h"
#include "stack/mapping/pose_track.h"
#include "stack/mapping/trike_log.h"
#include "stack/perception/euclidean_clustering.h"
#include "stack/perception/ground_removal.h"
#include "stack/perception/pole_gates.h"

namespace sws::mapping {

struct LandmarkSegmentationConfig {
  int window_scans = 150;             // n: 2 s at 75 Hz, 1.5-3 m of sidewalk
  // A scan taken less than this from the last one kept (slow or stopped) is skipped.
  double min_scan_spacing_m = 0.01;
  bool skip_scans_behind = true;  // ... and one from behind it along the trike's heading (AddsCoverage)
  double max_horizontal_range_m = 5.0;  // the sidewalk beside the trike, not across the street
  // The ground plane is fitted to points within this horizontal distance of the lidar: the
  // surface the trike rides on, not the street beyond the curb (which would leave the sidewalk
  // and everything standing on it as one cluster).
  double ground_fit_range_m = 1.2;
  perception::GroundRemovalConfig ground;
  perception::ClusteringConfig clustering;  // tolerance 0.10 m (paper)
  double merge_radius_m = 0.20;       // xy centroid distance for merging (paper)
  perception::PoleGateConfig gates;
  bool reject_window_edges = true;
  int edge_scans = 3;                 // a cluster with points in this many scans at either end is at the edge
  double duplicate_radius_m = 0.35;   // candidates this close from one sensor are one landmark
  // A pole-shaped cluster with a wall (a cluster at least wall_min_extent_m long over the ground
  // and wall_min_height_m tall) within wall_clearance_m of its centroid is part of the building:
  // a mullion of a glass front, a door frame (the paper's window-support false positives).
  // Street poles stand near the curb, metres from the facades.
  bool reject_at_wall = true;
  double wall_clearance_m = 0.7;
  double wall_min_extent_m = 1.0;
  double wall_min_height_m = 1.2;
  // A pole no thicker than this (a mullion, a sign) is against a wall already at a wall piece
  // thin_pole_wall_min_extent_m long, and is dropped too when an overlapping window rejected it.
  double wall_neighbour_max_signature_m = 0.07;
  double thin_pole_wall_min_extent_m = 0.75;
  // A pole no thicker than this that the lidar found against a wall in at least as many windows
  // as it found it free of one is the wall's: where the trike turns at a corner by a glass front,
  // some windows see the facade behind a mullion and others, more than one window away, do not
  // (tuning worlds 1-10: two false positives; the street poles found at a wall in some window
  // are trees of 0.13 m and more beside a facade).
  double wall_vote_max_signature_m = 0.1;
  // A cluster that fails the gates is searched for poles whose foot is cluttered (a chained
  // bike, a bench against a pole): its part above stem_band_bottom_m (over bikes, benches, bins
  // and hydrants) is clustered again, and the cluster's points under each pole-shaped part (its
  // radius plus stem_column_margin_m) are gated as a pole of their own.
  bool recover_stems = true;
  double stem_band_bottom_m = 1.1;
  double stem_column_margin_m = 0.05;
  // A stem is as wide within stem_taper_band_m of its top as of its bottom, to within this ratio.
  double stem_min_taper = 0.7;
  double stem_taper_band_m = 0.15;
  // A cluster that is not round because of something at its top (a sign's plate, whose bottom
  // edge the side lidars reach on a downhill) is gated again on its points up to post_top_m over
  // the ground: a pole's post is round there, and a person is taller still (the person gate's
  // 1.4 m). Tuning worlds 2, 3 and 8 lost a street sign each to the plate.
  bool recover_posts = true;
  double post_top_m = 1.6;
  bool voxel_clustering = true;       // false: PCL's EuclideanClusterExtraction (same clusters)

  template <class A>
  void Visit(A& a) {
    a("window_scans", window_scans, {4, 100000});
    a("min_scan_spacing_m", min_scan_spacing_m, {0.0, 1.0});
    a("skip_scans_behind", skip_scans_behind);
    a("max_horizontal_range_m", max_horizontal_range_m, {0.5, 100.0});
    a("ground_fit_range_m", ground_fit_range_m, {0.1, 100.0});
    a("ground", ground);
    a("clustering", clustering);
    a("merge_radius_m", merge_radius_m, {0.0, 5.0});
    a("gates", gates);
    a("reject_window_edges", reject_window_edges);
    a("edge_scans", edge_scans, {0, 1000});
    a("duplicate_radius_m", duplicate_radius_m, {0.0, 5.0});
    a("reject_at_wall", reject_at_wall);
    a("wall_clearance_m", wall_clearance_m, {0.0, 10.0});
    a("wall_min_extent_m", wall_min_extent_m, {0.0, 100.0});
    a("wall_min_height_m", wall_min_height_m, {0.0, 100.0});
    a("wall_neighbour_max_signature_m", wall_neighbour_max_signature_m, {0.0, 10.0});
    a("thin_pole_wall_min_extent_m", thin_pole_wall_min_extent_m, {0.0, 100.0});
    a("wall_vote_max_signature_m", wall_vote_max_signature_m, {0.0, 10.0});
    a("recover_stems", recover_stems);
    a("stem_band_bottom_m", stem_band_bottom_m, {0.0, 10.0});
    a("stem_column_margin_m", stem_column_margin_m, {0.0, 1.0});
    a("stem_min_taper", stem_min_taper, {0.0, 1.0});
    a("stem_taper_band_m", stem_taper_band_m, {0.01, 10.0});
    a("recover_posts", recover_posts);
    a("post_top_m", post_top_m, {0.1, 100.0});
    a("voxel_clustering", voxel_clustering);
  }
};

struct LandmarkCandidate {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // map frame
  double signature_m = 0.0;
  perception::ClusterShape shape;
  PoseSample pose;             // the trike when the cluster was scanned (its middle point's time)
  Eigen::Vector2d sensor_xy = Eigen::Vector2d::Zero();  // where the lidar was then (map frame)
  std::string sensor;
  int window = 0;  // of the view kept
  // The windows this sensor saw it in, first to last (overlapping windows' duplicates): two
  // candidates of one sensor whose spans overlap were apart in one window, so two poles.
  int first_window = 0, last_window = 0;
};

// Every cluster of every window with its verdict, for `sws map build --trace` (clusters.geojson).
struct ClusterTrace {
  Eigen::Vector3d centroid_m;  // map frame
  PoseSample pose;             // the trike when the cluster was scanned
  std::string sensor;
  int window = 0;
  std::string verdict;  // a GateVerdictName, "window_edge", "at_wall", or "stem" (a recovered pole)
  std::string gates;    // the GateVerdictName alone
  perception::ClusterShape shape;
};

struct SegmentationStats {
  int scans = 0;
  int slow_scans = 0;           // skipped: taken within min_scan_spacing_m of the last one kept
  int windows = 0;
  int64_t points = 0;           // registered points within range
  int clusters = 0;             // after merging
  std::map<std::string, int> verdicts;  // gate verdicts of clusters not at a window edge
  int edge_rejected = 0;        // pole-like clusters touching a window edge
  int wall_rejected = 0;        // pole-like clusters against a wall
  int duplicates = 0;           // candidates dropped as seen in an overlapping window
  int stems = 0;                // candidates recovered from a cluttered cluster (recover_stems)
  double register_s = 0, ground_s = 0, cluster_s = 0, gates_s = 0;  // wall time per stage
  std::vector<ClusterTrace>* trace = nullptr;  // when set, every cluster is recorded
  void Add(const SegmentationStats& o);
  // map.json's "segmentation" (docs/map-files.md), without the candidates' count.
  io::Json ToJson() const;
};

// The poles standing in a cluster that failed the gates because clutter at their foot joined
// them to it (a bike chained to a lamp post and the tree beside it): the cluster's points at
// least stem_band_bottom_m above the ground are clustered again, and each part that passes the
// gates and keeps its width to its top (unlike a person's upper body) is a stem. Returns, per stem, the cluster's points (all heights) within the stem's
// radius plus stem_column_margin_m of its axis, ascending. None when a part of that upper band is
// neither pole-shaped nor too small to matter (a wall behind glass).
std::vector<perception::Cluster> PoleColumns(const perception::Points3& points, const perception::Cluster& cluster,
                                             const perception::GroundPlane& plane,
                                             const LandmarkSegmentationConfig& config, const Eigen::Vector2d& viewpoint_xy);

// Whether a scan taken from `sensor` (map frame, the trike heading heading_rad) adds ground to a
// window after the last one kept, from last_kept: one from where the last was taken adds
// weight, not coverage (at least min_scan_spacing_m, so that a window is n scans of ground long
// however slowly the trike goes and a pole fits inside one), and so does one from behind it
// (skip_scans_behind: backing up, rolling back while stopped, driving again over ground already
// scanned), which would stretch a pole beside it over more than half a window's scans, and no
// window would hold it whole. Tuning worlds 4, 7, 9 and 10 lost a pole each that way.
bool AddsCoverage(const Eigen::Vector3d& sensor, const Eigen::Vector3d& last_kept, double heading_rad,
                  const LandmarkSegmentationConfig& config);

// The points of `cluster` at most post_top_m above the ground, ascending (recover_posts).
perception::Cluster PostBelowTop(const perception::Points3& points, const perception::Cluster& cluster,
                                 const perception::GroundPlane& plane, const LandmarkSegmentationConfig& config);

// Candidates from one side lidar stream, in time order.
std::vector<LandmarkCandidate> SegmentLandmarks(const io::Recording& log, const std::string& stream,
                                                const PoseTrack& track, const TrikeGeometry& geometry,
                                                const LandmarkSegmentationConfig& config, SegmentationStats& stats);

}  // namespace sws::mapping
