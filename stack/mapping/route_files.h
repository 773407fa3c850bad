// route.geojson (docs/map-files.md, docs/world-files.md): a route network as RFC 7946 features
// in the layout of a world's ground-truth route.geojson, so the same tools read both: a Point
// per node (feature: node, id, x_m, y_m, z_m) and a LineString per directed edge (feature: edge,
// from, to, length_m, speed_limit_mps, stop, weight_s, closed, street).
#pragma once

#include <filesystem>
#include <string>

#include "stack/common/map_frame.h"
#include "stack/io/geojson.h"
#include "stack/mapping/route_generation.h"

namespace sws::mapping {

// The collection's properties carry the map frame, `kind`, closed_loop and the counts.
io::Json RouteGeoJson(const MapFrame& frame, const RouteNetwork& route, const std::string& kind = "route_network");

struct RouteNetworkFile {
  GeoOrigin origin;
  std::string kind;  // "route_network" (sws map build) or "ground_truth_route_network" (a world)
  RouteNetwork route;
};
// Reads the nodes and edges of a file written by RouteGeoJson or `sws world generate` (other
// features, destinations and the loop, are skipped). Throws InputError naming the file and the
// feature for anything malformed: node ids not 0..N-1 each once, an edge naming an unknown
// node, a missing or mistyped property, a speed limit that is not positive.
RouteNetworkFile ReadRouteGeoJson(const std::filesystem::path& file);

// Counts and crossings of a generated route, for map.json.
io::Json RouteSummaryJson(const RouteNetwork& route);

}  // namespace sws::mapping
