#include "stack/io/route_geojson.h"

#include <cmath>

#include "stack/common/rounding.h"

namespace sws::io {

namespace {
}  // namespace

Json RouteNodeFeature(const MapFrame& frame, int id, const Eigen::Vector2d& xy_m, double z_m) {
  return GeoJsonPoint(frame, xy_m,
                      {{"feature", "node"}, {"id", id}, {"x_m", RoundTo(xy_m.x(), 1e-4)}, {"y_m", RoundTo(xy_m.y(), 1e-4)}, {"z_m", RoundTo(z_m, 1e-4)}});
}

Json RouteEdgeFeature(const MapFrame& frame, const Eigen::Vector2d& from_xy_m, const Eigen::Vector2d& to_xy_m,
                      const RouteEdgeFields& e) {
  return GeoJsonLineString(frame, {from_xy_m, to_xy_m},
                           {{"feature", "edge"},
                            {"from", e.from},
                            {"to", e.to},
                            {"length_m", RoundTo(e.length_m, 1e-4)},
                            {"speed_limit_mps", e.speed_limit_mps},
                            {"stop", e.stop},
                            {"weight_s", RoundTo(e.weight_s, 1e-4)},
                            {"closed", e.closed},
                            {"street", e.street}});
}

}  // namespace sws::io
