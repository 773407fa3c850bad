// Route network generation (paper section 4.4): the graph G(V, E) the chair's global planner
// searches (section 5.5.2). The refined trike trajectory is sampled into waypoints; each pair of
// neighbours gets a directed edge each way with its 3D length, speed limit, stop condition and
// weight = expected travel time. Street crossings are suggested from the elevation profile (a
// curb-cut ramp down, a stretch of street, a ramp up), and the operator's annotations
// (annotations_file.h) are applied on top: the paper annotated its six crossings by hand.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/mapping/annotations_file.h"
#include "stack/mapping/pose_track.h"

namespace sws::mapping {

struct RouteGenerationConfig {
  // "refined": the refinement's planar trajectory (section 4.3) with the pose EKF's z and pitch
  // at the same instants; "poses": the pose EKF's track alone. Used by BuildMap.
  std::string trajectory = "refined";
  // Edges are at most this long (m); the world's route.waypoint_spacing_m.
  double waypoint_spacing_m = 5.0;
  // Extra waypoints (at corners) keep the drive within this of the edges between them (m).
  double max_deviation_m = 0.15;
  // Semantics, as the world's route spec: sidewalk and crossing limits (m/s), and the expected
  // wait at a stop condition (s) added to a stop edge's weight.
  double sidewalk_speed_mps = 1.2;
  double crossing_speed_mps = 1.0;
  double stop_wait_s = 20.0;
  // The drive is a closed loop when, after half its length, it comes back within this of where
  // it started (m) and goes round (it encloses at least this times its length in area; an
  // out-and-back drive does not). It is cut at the closest approach and closed to the start.
  double loop_closure_radius_m = 5.0;
  // The elevation profile is resampled every sample_spacing_m of xy path length (m).
  double sample_spacing_m = 0.1;
  // The drive's swerves shorter than half this (m of path) are taken out: x and y become running
  // medians over it (corners stay). 0: the drive as it was ridden.
  double swerve_window_m = 16.0;
  // Rounded corners are sharpened (SharpenCorners): a turn of at least corner_min_turn_rad within
  // corner_arc_m (m), straight legs of corner_leg_m (m) on either side, and a corner at most
  // corner_max_shift_m (m) from the ridden arc. corner_arc_m 0: off.
  double corner_min_turn_rad = 1.0;
  double corner_arc_m = 8.0;
  double corner_leg_m = 8.0;
  double corner_max_shift_m = 3.0;
  // Crossing suggestions: a stretch whose elevation dips below both sides (the profile's
  // morphological closing minus the profile) by crossing_min_depth_m to crossing_max_depth_m
  // (m), with walls (25 % to 75 % of the dip) at most ramp_max_width_m long (m), and curb to
  // curb crossing_min_length_m to crossing_max_length_m long (m). A crossing whose street is not
  // below both sidewalks (one falling by more than the curb height across, or a valley's foot)
  // makes no such dip: annotate it.
  bool suggest_crossings = true;
  double crossing_min_depth_m = 0.07;   // half a 0.15 m curb; the pose EKF sees 0.13-0.17 m
  double crossing_max_depth_m = 0.5;
  double ramp_max_width_m = 3.0;        // 1.0-1.5 m measured: the ramp seen through the wheelbase
  double crossing_min_length_m = 4.0;
  double crossing_max_length_m = 30.0;
  // Beside each ramp is a level landing (ADA: at least 0.91 m at no more than 2 %): over
  // landing_length_m (m) just outside each wall the elevation varies by at most
  // landing_max_rise_m (m; a 5 % grade, with room for the pose EKF's z). The foot of a hill next
  // to a hump also makes a steep-walled dip; its sides are not level.
  double landing_length_m = 1.0;
  double landing_max_rise_m = 0.05;
  // The curb is curb_ramp_length_m / 2 outside the middle of each ramp (m; a 1:12 curb cut for
  // a 0.15 m curb is 1.8 m). The trike pitches as soon as its front wheel meets a ramp, so the
  // tracked base_link (rear axle) elevation changes half a wheelbase early: attitude_lead_m (m,
  // half the trike's 1.15 m wheelbase) moves the ramps forward along the drive; 0 for a
  // trajectory whose z is base_link's own (pose_source: ground_truth).
  double curb_ramp_length_m = 1.8;
  double attitude_lead_m = 0.575;
  // An annotated position further than this from the drive is an error (m).
  double annotation_snap_m = 5.0;

  template <class A>
  void Visit(A& a) {
    a("trajectory", trajectory, OneOf{{"refined", "poses"}});
    a("waypoint_spacing_m", waypoint_spacing_m, {1.0, 50.0});
    a("max_deviation_m", max_deviation_m, {0.01, 5.0});
    a("sidewalk_speed_mps", sidewalk_speed_mps, {0.1, 3.0});
    a("crossing_speed_mps", crossing_speed_mps, {0.1, 3.0});
    a("stop_wait_s", stop_wait_s, {0.0, 600.0});
    a("loop_closure_radius_m", loop_closure_radius_m, {0.0, 100.0});
    a("sample_spacing_m", sample_spacing_m, {0.01, 0.25});
    a("swerve_window_m", swerve_window_m, {0.0, 1000.0});
    a("corner_min_turn_rad", corner_min_turn_rad, {0.1, 3.0});
    a("corner_arc_m", corner_arc_m, {0.0, 100.0});
    a("corner_leg_m", corner_leg_m, {0.5, 100.0});
    a("corner_max_shift_m", corner_max_shift_m, {0.0, 100.0});
    a("suggest_crossings", suggest_crossings);
    a("crossing_min_depth_m", crossing_min_depth_m, {0.01, 2.0});
    a("crossing_max_depth_m", crossing_max_depth_m, {0.01, 5.0});
    a("ramp_max_width_m", ramp_max_width_m, {0.1, 20.0});
    a("crossing_min_length_m", crossing_min_length_m, {0.5, 100.0});
    a("crossing_max_length_m", crossing_max_length_m, {1.0, 200.0});
    a("landing_length_m", landing_length_m, {0.0, 10.0});
    a("landing_max_rise_m", landing_max_rise_m, {0.0, 1.0});
    a("curb_ramp_length_m", curb_ramp_length_m, {0.0, 10.0});
    a("attitude_lead_m", attitude_lead_m, {-5.0, 5.0});
    a("annotation_snap_m", annotation_snap_m, {0.1, 100.0});
  }
};

struct RouteNode {
  int id = 0;  // its index in RouteNetwork::nodes
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();  // map frame
  double elevation_m = 0.0;  // of base_link on the drive (generated) or of the surface (a world's)
};

struct RouteEdge {
  int from = 0, to = 0;  // node ids
  double length_m = 0.0;  // 3D, between the nodes
  double speed_limit_mps = 0.0;
  bool stop = false;      // the user decides when to go (street crossings)
  double weight_s = 0.0;  // expected travel time, the global planner's cost
  bool closed = false;    // not to be planned through
  std::string street;
};

// A street crossing of the generated route: one stop edge each way, curb to curb.
struct RouteCrossing {
  std::string source;  // "suggested" (elevation profile) or "annotated"
  std::string name;    // the annotation's name; "" when suggested
  double start_s_m = 0.0, end_s_m = 0.0;  // along the drive (m)
  Eigen::Vector2d start_m = Eigen::Vector2d::Zero(), end_m = Eigen::Vector2d::Zero();  // curbs
  double depth_m = std::numeric_limits<double>::quiet_NaN();  // of the dip; NaN: annotated
  bool stop = true;
  double speed_limit_mps = 0.0;
  std::string street;
};

struct RouteNetwork {
  std::vector<RouteNode> nodes;
  std::vector<RouteEdge> edges;  // each stretch once each way, in drive order
  bool closed_loop = false;
  // Generation only (empty when read from a file):
  std::vector<RouteCrossing> crossings;  // in drive order, after the annotations
  double drive_length_m = 0.0;           // xy path length used, after the loop cut (m)
  int suggested_crossings = 0;           // found in the profile, before the annotations
  int removed_crossings = 0;             // suggested ones removed or redefined by annotations
  int annotated_crossings = 0;
  int annotated_edges = 0;               // edges a stretch annotation changed
};

// Expected travel time of an edge (s): length / speed limit, plus stop_wait_s on a stop edge.
double EdgeWeightS(const RouteEdge& edge, double stop_wait_s);

// Builds the route network from a trajectory (time order); a trajectory that never moves gives
// an empty network. Throws InputError naming the annotation when one does not apply to the
// drive: a position further than annotation_snap_m from it, a removal with no suggested
// crossing within its radius, a crossing overlapping another annotated one, a stretch that
// touches no edge.
RouteNetwork GenerateRoute(const PoseTrack& track, const RouteGenerationConfig& config,
                           const RouteAnnotations& annotations = {});

}  // namespace sws::mapping
