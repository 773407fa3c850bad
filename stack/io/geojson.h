// GeoJSON as RFC 7946 has it: WGS84 longitude/latitude coordinates, so QGIS, GDAL and web maps
// place features where they belong; map-frame metres go in each feature's properties, and the
// map frame (UTM zone and origin) in the collection's "properties" member.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "stack/common/map_frame.h"

namespace sws::io {

using Json = nlohmann::ordered_json;

// [longitude, latitude] of a map-frame point, rounded to 1e-9 degrees (0.1 mm).
Json GeoJsonPosition(const MapFrame& frame, const Eigen::Vector2d& map_xy);

Json GeoJsonPoint(const MapFrame& frame, const Eigen::Vector2d& map_xy, Json properties);
Json GeoJsonLineString(const MapFrame& frame, const std::vector<Eigen::Vector2d>& map_xy, Json properties);
// A closed ring (the first point is repeated at the end), counter-clockwise as RFC 7946 asks.
Json GeoJsonPolygon(const MapFrame& frame, std::vector<Eigen::Vector2d> ring_xy, Json properties);

// A FeatureCollection whose "properties" hold the map frame and `properties`.
Json GeoJsonCollection(const MapFrame& frame, Json features, Json properties = Json::object());

// Parses the map frame back out of a collection written by GeoJsonCollection.
GeoOrigin GeoJsonOrigin(const Json& collection);

}  // namespace sws::io
