// The files of a map folder (docs/map-files.md): landmarks_v1.geojson and landmarks.geojson
// (RFC 7946 points, map-frame metres, covariance and signature in the properties), route.geojson
// and map.json.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "stack/common/map_frame.h"
#include "stack/io/geojson.h"
#include "stack/io/recording.h"
#include "stack/mapping/landmark.h"

namespace sws::mapping {

// The world a map was made in, as the trike's log names it: a simulated world's spec name and
// world seed; empty for a map of real data. A map, a log and a world that disagree on it are an
// error (`sws localize`, `sws map eval`).
struct MapIdentity {
  std::string world;
  std::optional<uint64_t> world_seed;
};

// kind: "landmark_map_v1" or "landmark_map_v2". The identity goes into the collection's
// properties ("world", "world_seed") when it names a world.
io::Json LandmarkMapGeoJson(const MapFrame& frame, const LandmarkMap& map, const std::string& kind,
                            const MapIdentity& identity = {});

struct LandmarkMapFile {
  GeoOrigin origin;
  LandmarkMap landmarks;
  MapIdentity identity;
};
// Reads a file written by LandmarkMapGeoJson (or a world's landmarks.geojson: x_m, y_m, id,
// radius_m; its positions are exact, covariance zero; its name and seed are the identity). Throws InputError naming the file and
// feature for anything malformed.
LandmarkMapFile ReadLandmarkMapGeoJson(const std::filesystem::path& file);
// The same from the JSON of such a file; `name` names it in errors. A map read back from what
// LandmarkMapGeoJson wrote is the map a reader of the file gets, to its rounding.
LandmarkMapFile ParseLandmarkMapGeoJson(const io::Json& json, const std::string& name);

// Reads a JSON file; throws InputError naming it when missing or malformed.
io::Json ReadJsonFile(const std::filesystem::path& file);

}  // namespace sws::mapping

namespace sws::mapping {

// The world a log was recorded in (its metadata's world and world_seed).
MapIdentity WorldOfLog(const io::Recording& log);

// Throws InputError "`what`: ... of world W seed S, ... of world W seed T" when both name a world
// seed and they differ, or both name a world and it differs.
void CheckSameWorld(const MapIdentity& a, const std::string& a_name, const MapIdentity& b, const std::string& b_name);

}  // namespace sws::mapping
