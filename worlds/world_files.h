// The files `sws world generate` writes beside world.xml: landmarks.geojson, route.geojson and
// world.json (see docs/world-files.md for every key).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "worlds/world.h"

namespace sws::worlds {

// A Point per pole: id, type, radius_m, height_m, x_m, y_m, base_elevation_m, surface, ...
nlohmann::ordered_json LandmarksGeoJson(const World& world);
// Nodes, directed edges and destinations of the route network, and the loop.
nlohmann::ordered_json RouteGeoJson(const World& world);
// A Point per distractor (facade corners, window and door supports, fence posts, people, benches,
// bikes): what a pole detector may mistake for a pole. `sws map eval` names false positives by it.
nlohmann::ordered_json DistractorsGeoJson(const World& world);
// anchors.yaml as the spec's `anchors` says (AnchorsSpec): the tree or lamp post nearest each
// block corner the loop passes and every spacing_m of the loop, its position perturbed by
// N(0, sigma_m^2) per axis like a click on a satellite image (seeded by the world seed).
std::string AnchorsYaml(const World& world);
// Summary figures of the world (world.json).
nlohmann::ordered_json WorldSummary(const World& world);

// Number of MuJoCo geoms the world's MJCF defines.
int GeomCount(const World& world);

}  // namespace sws::worlds
