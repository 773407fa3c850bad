// Scoring a route network against a world's ground-truth route.geojson (`sws map eval`,
// docs/map-files.md): geometry (Hausdorff distance between the two networks' polylines), the
// street crossings (stop edges, curb to curb), total length, strong connectivity, each edge's
// stop flag and speed limit, and the weights (expected travel time).
#pragma once

#include <string>
#include <vector>

#include "stack/io/geojson.h"
#include "stack/mapping/route_generation.h"

namespace sws::mapping {

struct RouteScoreConfig {
  // Largest distance between the networks and between matched crossing ends (m). The loop runs
  // 1.5 m from the curb on a 3 m sidewalk: within 1.0 m a waypoint is still on the sidewalk with
  // 0.5 m to spare, and a crossing end within 1.0 m of the curb is before the street, on the
  // sidewalk or the 1.8 m curb ramp, where the chair can wait.
  double distance_tolerance_m = 1.0;
  // Largest relative difference of the total lengths (each stretch counted once).
  double length_tolerance_fraction = 0.01;
};

// One ground-truth crossing (its stop edges, undirected) and the generated one matched to it.
struct CrossingScore {
  int truth_from = -1, truth_to = -1;  // truth node ids
  int from = -1, to = -1;              // generated node ids of the nearest generated crossing
  double error_m = -1.0;               // larger end distance to it (either way round); -1: none
  bool found = false;                  // matched within the tolerance
};

struct RouteScore {
  RouteScoreConfig config;
  int nodes = 0, edges = 0, stop_edges = 0, closed_edges = 0;
  int truth_nodes = 0, truth_edges = 0, truth_stop_edges = 0, truth_closed_edges = 0;
  // Largest distance from the truth's edges (sampled every 0.25 m, nodes included) to the
  // generated ones, the other way round, and the larger of the two (m, xy).
  double truth_to_route_max_m = 0.0, route_to_truth_max_m = 0.0, hausdorff_m = 0.0;
  int crossings = 0, truth_crossings = 0;  // undirected stop stretches
  int crossings_found = 0, crossings_missed = 0, crossings_extra = 0;
  double crossing_max_error_m = 0.0;  // over the found ones
  std::vector<CrossingScore> crossing_details;
  double length_m = 0.0, truth_length_m = 0.0, length_error_fraction = 0.0;  // each stretch once
  bool strongly_connected = false, truth_strongly_connected = false;  // over all edges
  // Generated edges whose stop flag or speed limit differ from those of the nearest truth edge
  // running the same way.
  int semantic_mismatches = 0;
  // Every weight is length / speed limit, plus one common stop wait on the stop edges.
  bool weights_consistent = false;
  double stop_wait_s = -1.0, truth_stop_wait_s = -1.0;  // implied by the stop edges; -1: none
  std::vector<std::string> failures;  // the criteria that failed, for people
  bool matches_truth = false;  // every criterion holds
};

RouteScore ScoreRoute(const RouteNetwork& route, const RouteNetwork& truth, const RouteScoreConfig& config = {});

// Every node reaches every other along the directed edges (closed ones included); false when
// there are no nodes.
bool IsStronglyConnected(const RouteNetwork& route);

io::Json ToJson(const RouteScore& score);

}  // namespace sws::mapping
