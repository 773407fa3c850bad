// The features of route.geojson (docs/world-files.md), one schema for the route network a world
// generates and the one `sws map build` makes from a drive: a Point per waypoint, a LineString
// per directed edge.
#pragma once

#include <string>

#include "stack/io/geojson.h"

namespace sws::io {

struct RouteEdgeFields {
  int from = 0, to = 0;             // node ids
  double length_m = 0.0;            // 3D
  double speed_limit_mps = 0.0;
  bool stop = false;
  double weight_s = 0.0;            // expected travel time
  bool closed = false;
  std::string street;
};

Json RouteNodeFeature(const MapFrame& frame, int id, const Eigen::Vector2d& xy_m, double z_m);
Json RouteEdgeFeature(const MapFrame& frame, const Eigen::Vector2d& from_xy_m, const Eigen::Vector2d& to_xy_m,
                      const RouteEdgeFields& edge);

}  // namespace sws::io
