#include "stack/io/route_geojson.h"

#include <cmath>

namespace sws::io {

namespace {
double Round(double v) { return std::round(v / 1e-4) * 1e-4; }
}  // namespace

Json RouteNodeFeature(const MapFrame& frame, int id, const Eigen::Vector2d& xy_m, double z_m) {
  return GeoJsonPoint(frame, xy_m,
                      {{"feature", "node"}, {"id", id}, {"x_m", Round(xy_m.x())}, {"y_m", Round(xy_m.y())}, {"z_m", Round(z_m)}});
}

Json RouteEdgeFeature(const MapFrame& frame, const Eigen::Vector2d& from_xy_m, const Eigen::Vector2d& to_xy_m,
                      const RouteEdgeFields& e) {
  return GeoJsonLineString(frame, {from_xy_m, to_xy_m},
                           {{"feature", "edge"},
                            {"from", e.from},
                            {"to", e.to},
                            {"length_m", Round(e.length_m)},
                            {"speed_limit_mps", e.speed_limit_mps},
                            {"stop", e.stop},
                            {"weight_s", Round(e.weight_s)},
                            {"closed", e.closed},
                            {"street", e.street}});
}

}  // namespace sws::io
