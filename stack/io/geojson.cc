#include "stack/io/geojson.h"

#include <cmath>

#include "stack/common/error.h"
#include "stack/common/rounding.h"

namespace sws::io {
namespace {


}  // namespace

Json GeoJsonPosition(const MapFrame& frame, const Eigen::Vector2d& map_xy) {
  const LatLon ll = frame.ToGeographic(map_xy);
  return Json::array({RoundTo(ll.longitude_deg, 1e-9), RoundTo(ll.latitude_deg, 1e-9)});
}

Json GeoJsonPoint(const MapFrame& frame, const Eigen::Vector2d& map_xy, Json properties) {
  return Json{{"type", "Feature"},
              {"geometry", {{"type", "Point"}, {"coordinates", GeoJsonPosition(frame, map_xy)}}},
              {"properties", std::move(properties)}};
}

Json GeoJsonLineString(const MapFrame& frame, const std::vector<Eigen::Vector2d>& map_xy, Json properties) {
  Json coords = Json::array();
  for (const auto& p : map_xy) coords.push_back(GeoJsonPosition(frame, p));
  return Json{{"type", "Feature"},
              {"geometry", {{"type", "LineString"}, {"coordinates", std::move(coords)}}},
              {"properties", std::move(properties)}};
}

Json GeoJsonPolygon(const MapFrame& frame, std::vector<Eigen::Vector2d> ring_xy, Json properties) {
  double area2 = 0.0;
  for (size_t i = 0; i < ring_xy.size(); ++i) {
    const auto& a = ring_xy[i];
    const auto& b = ring_xy[(i + 1) % ring_xy.size()];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  if (area2 < 0) std::reverse(ring_xy.begin(), ring_xy.end());
  Json ring = Json::array();
  for (const auto& p : ring_xy) ring.push_back(GeoJsonPosition(frame, p));
  if (!ring_xy.empty()) ring.push_back(GeoJsonPosition(frame, ring_xy.front()));
  return Json{{"type", "Feature"},
              {"geometry", {{"type", "Polygon"}, {"coordinates", Json::array({std::move(ring)})}}},
              {"properties", std::move(properties)}};
}

Json GeoJsonCollection(const MapFrame& frame, Json features, Json properties) {
  Json map_frame = {
      {"crs_note", "coordinates are WGS84 lon/lat (RFC 7946); x_m/y_m are map-frame metres: "
                   "UTM easting/northing minus the origin's"},
      {"utm_zone", frame.utm_zone()},
      {"hemisphere", frame.north() ? "N" : "S"},
      {"utm_epsg", frame.EpsgCode()},
      {"origin_latitude_deg", frame.origin().latitude_deg},
      {"origin_longitude_deg", frame.origin().longitude_deg},
      {"origin_altitude_m", frame.origin().altitude_m},
      {"origin_easting_m", frame.origin_easting_m()},
      {"origin_northing_m", frame.origin_northing_m()}};
  Json props = {{"map_frame", std::move(map_frame)}};
  for (auto& [k, v] : properties.items()) props[k] = v;
  return Json{{"type", "FeatureCollection"}, {"properties", std::move(props)}, {"features", std::move(features)}};
}

GeoOrigin GeoJsonOrigin(const Json& collection) {
  if (!collection.contains("properties") || !collection["properties"].contains("map_frame")) {
    throw InputError("GeoJSON collection has no properties.map_frame (not written by sws?)");
  }
  const Json& f = collection["properties"]["map_frame"];
  GeoOrigin o;
  o.latitude_deg = f.at("origin_latitude_deg").get<double>();
  o.longitude_deg = f.at("origin_longitude_deg").get<double>();
  o.altitude_m = f.at("origin_altitude_m").get<double>();
  return o;
}

}  // namespace sws::io
