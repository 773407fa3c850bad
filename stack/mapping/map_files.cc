#include "stack/mapping/map_files.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "stack/common/error.h"
#include "stack/common/rounding.h"

namespace sws::mapping {

namespace {

std::string Describe(const MapIdentity& id) {
  std::string out = id.world.empty() ? "an unnamed world" : "world " + id.world;
  if (id.world_seed) out += " (world seed " + std::to_string(*id.world_seed) + ")";
  return out;
}

}  // namespace

MapIdentity WorldOfLog(const io::Recording& log) {
  MapIdentity id;
  id.world = log.Metadata("world").value_or("");
  if (const std::optional<std::string> seed = log.Metadata("world_seed")) {
    try {
      id.world_seed = std::stoull(*seed);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: metadata world_seed '{}' is not a whole number", log.name(), *seed));
    }
  }
  return id;
}

void CheckSameWorld(const MapIdentity& a, const std::string& a_name, const MapIdentity& b, const std::string& b_name) {
  const bool names_differ = !a.world.empty() && !b.world.empty() && a.world != b.world;
  const bool seeds_differ = a.world_seed && b.world_seed && *a.world_seed != *b.world_seed;
  if (names_differ || seeds_differ)
    throw InputError(fmt::format("{} is of {}, but {} is of {}: one of them is of another world", a_name, Describe(a), b_name,
                                 Describe(b)));
}

io::Json LandmarkMapGeoJson(const MapFrame& frame, const LandmarkMap& map, const std::string& kind, const MapIdentity& identity) {
  io::Json features = io::Json::array();
  for (const Landmark& l : map) {
    const Eigen::Matrix2d& c = l.covariance_m2;
    features.push_back(io::GeoJsonPoint(frame, l.position_m,
                                        {{"id", l.id},
                                         {"x_m", RoundTo(l.position_m.x(), 1e-4)},
                                         {"y_m", RoundTo(l.position_m.y(), 1e-4)},
                                         {"covariance_m2", {RoundTo(c(0, 0), 1e-6), RoundTo(c(0, 1), 1e-6), RoundTo(c(1, 1), 1e-6)}},
                                         {"sigma_m", RoundTo(std::sqrt(std::max(0.0, c.eigenvalues().real().maxCoeff())), 1e-4)},
                                         {"signature_m", RoundTo(l.signature_m, 1e-4)},
                                         {"signature_sigma_m", RoundTo(l.signature_sigma_m, 1e-4)},
                                         {"observations", l.observations},
                                         {"height_m", RoundTo(l.height_m, 1e-3)}}));
  }
  io::Json properties = {{"kind", kind}, {"count", map.size()}};
  if (!identity.world.empty()) properties["world"] = identity.world;
  if (identity.world_seed) properties["world_seed"] = *identity.world_seed;
  return io::GeoJsonCollection(frame, std::move(features), properties);
}

io::Json ReadJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return io::Json::parse(text.str());
  } catch (const io::Json::exception& e) {
    throw InputError(file.string() + ": not valid JSON: " + e.what());
  }
}

LandmarkMapFile ReadLandmarkMapGeoJson(const std::filesystem::path& file) {
  return ParseLandmarkMapGeoJson(ReadJsonFile(file), file.string());
}

LandmarkMapFile ParseLandmarkMapGeoJson(const io::Json& j, const std::string& name) {
  LandmarkMapFile out;
  try {
    out.origin = io::GeoJsonOrigin(j);
  } catch (const std::exception& e) {
    throw InputError(name + ": no map frame in the collection's properties: " + e.what());
  }
  // A map names its world as "world" and "world_seed"; a world's own file as "name" and "seed".
  if (j.contains("properties") && j["properties"].is_object()) {
    const io::Json& p = j["properties"];
    const bool own = p.value("kind", "") == "ground_truth_landmarks";
    const char* world_key = own ? "name" : "world";
    const char* seed_key = own ? "seed" : "world_seed";
    if (p.contains(world_key) && p[world_key].is_string()) out.identity.world = p[world_key].get<std::string>();
    if (p.contains(seed_key)) {
      if (!p[seed_key].is_number_unsigned())
        throw InputError(name + ": properties." + seed_key + " is not a non-negative whole number");
      out.identity.world_seed = p[seed_key].get<uint64_t>();
    }
  }
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(name + ": no 'features' array");
  int index = 0;
  for (const io::Json& f : j["features"]) {
    const std::string where = name + ": features[" + std::to_string(index++) + "]";
    if (!f.contains("properties") || !f["properties"].is_object()) throw InputError(where + ": no properties");
    const io::Json& p = f["properties"];
    auto number = [&](const char* key) {
      if (!p.contains(key) || !p[key].is_number()) throw InputError(where + ": properties." + key + " missing or not a number");
      return p[key].get<double>();
    };
    Landmark l;
    l.id = static_cast<int>(number("id"));
    l.position_m = {number("x_m"), number("y_m")};
    if (p.contains("covariance_m2")) {
      const io::Json& c = p["covariance_m2"];
      if (!c.is_array() || c.size() != 3) throw InputError(where + ": covariance_m2 is not [xx, xy, yy]");
      l.covariance_m2 << c[0].get<double>(), c[1].get<double>(), c[1].get<double>(), c[2].get<double>();
    } else {
      l.covariance_m2.setZero();  // a world's ground truth: exact
    }
    if (p.contains("signature_m")) l.signature_m = number("signature_m");
    else if (p.contains("radius_m")) l.signature_m = number("radius_m");
    if (p.contains("signature_sigma_m")) l.signature_sigma_m = number("signature_sigma_m");
    if (p.contains("observations")) l.observations = static_cast<int>(number("observations"));
    if (p.contains("height_m")) l.height_m = number("height_m");
    out.landmarks.push_back(l);
  }
  return out;
}

}  // namespace sws::mapping
