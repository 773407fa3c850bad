#include "stack/mapping/map_files.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <fstream>
#include <sstream>

#include "stack/common/error.h"

namespace sws::mapping {

namespace {
double Round(double v, double step = 1e-6) { return std::round(v / step) * step; }
}  // namespace

io::Json LandmarkMapGeoJson(const MapFrame& frame, const LandmarkMap& map, const std::string& kind) {
  io::Json features = io::Json::array();
  for (const Landmark& l : map) {
    const Eigen::Matrix2d& c = l.covariance_m2;
    features.push_back(io::GeoJsonPoint(frame, l.position_m,
                                        {{"id", l.id},
                                         {"x_m", Round(l.position_m.x(), 1e-4)},
                                         {"y_m", Round(l.position_m.y(), 1e-4)},
                                         {"covariance_m2", {Round(c(0, 0)), Round(c(0, 1)), Round(c(1, 1))}},
                                         {"sigma_m", Round(std::sqrt(std::max(0.0, c.eigenvalues().real().maxCoeff())), 1e-4)},
                                         {"signature_m", Round(l.signature_m, 1e-4)},
                                         {"signature_sigma_m", Round(l.signature_sigma_m, 1e-4)},
                                         {"observations", l.observations},
                                         {"height_m", Round(l.height_m, 1e-3)}}));
  }
  return io::GeoJsonCollection(frame, std::move(features), {{"kind", kind}, {"count", map.size()}});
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
  const io::Json j = ReadJsonFile(file);
  LandmarkMapFile out;
  try {
    out.origin = io::GeoJsonOrigin(j);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": no map frame in the collection's properties: " + e.what());
  }
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(file.string() + ": no 'features' array");
  int index = 0;
  for (const io::Json& f : j["features"]) {
    const std::string where = file.string() + ": features[" + std::to_string(index++) + "]";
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
    if (p.contains("observations")) l.observations = static_cast<int>(number("observations"));
    out.landmarks.push_back(l);
  }
  return out;
}

}  // namespace sws::mapping
