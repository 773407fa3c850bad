// The files of a map folder (docs/map-files.md): landmarks_v1.geojson and landmarks.geojson
// (RFC 7946 points, map-frame metres, covariance and signature in the properties), route.geojson
// and map.json.
#pragma once

#include <filesystem>
#include <string>

#include "stack/common/map_frame.h"
#include "stack/io/geojson.h"
#include "stack/mapping/landmark.h"

namespace sws::mapping {

// kind: "landmark_map_v1" or "landmark_map_v2".
io::Json LandmarkMapGeoJson(const MapFrame& frame, const LandmarkMap& map, const std::string& kind);

struct LandmarkMapFile {
  GeoOrigin origin;
  LandmarkMap landmarks;
};
// Reads a file written by LandmarkMapGeoJson (or a world's landmarks.geojson: x_m, y_m, id,
// radius_m; its positions are exact, covariance zero). Throws InputError naming the file and
// feature for anything malformed.
LandmarkMapFile ReadLandmarkMapGeoJson(const std::filesystem::path& file);

// Reads a JSON file; throws InputError naming it when missing or malformed.
io::Json ReadJsonFile(const std::filesystem::path& file);

}  // namespace sws::mapping
