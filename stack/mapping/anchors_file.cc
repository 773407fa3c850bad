#include "stack/mapping/anchors_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "stack/common/config.h"
#include "stack/common/error.h"

namespace sws::mapping {

namespace {

struct AnchorEntry {
  std::string name;
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double latitude_deg = kUnset, longitude_deg = kUnset, x_m = kUnset, y_m = kUnset;  // NaN: absent
  double sigma_m = 0.3;
  int landmark_id = -1;
  int truth_pole_id = -1;  // written by `sws world generate`, for evaluation; not used here

  template <class A>
  void Visit(A& a) {
    a("name", name);
    a("latitude_deg", latitude_deg, {-90.0, 90.0});
    a("longitude_deg", longitude_deg, {-180.0, 180.0});
    a("x_m", x_m, {-1e7, 1e7});
    a("y_m", y_m, {-1e7, 1e7});
    a("sigma_m", sigma_m, {1e-4, 100.0});
    a("landmark_id", landmark_id, {-1, 1'000'000'000});
    a("truth_pole_id", truth_pole_id, {-1, 1'000'000'000});
  }
};

struct AnchorsFileSpec {
  std::string world;
  int64_t seed = -1;  // absent
  std::vector<AnchorEntry> anchors;

  template <class A>
  void Visit(A& a) {
    a("world", world);
    a("seed", seed, {0.0, 9.2e18});
    a.Required("anchors", anchors);
  }
};

}  // namespace

AnchorsFile LoadAnchors(const std::filesystem::path& file, const MapFrame& frame) {
  const AnchorsFileSpec spec = LoadConfigFile<AnchorsFileSpec>(file);
  AnchorsFile result;
  result.identity.world = spec.world;
  if (spec.seed >= 0) result.identity.world_seed = static_cast<uint64_t>(spec.seed);
  std::vector<Anchor>& out = result.anchors;
  for (size_t i = 0; i < spec.anchors.size(); ++i) {
    const AnchorEntry& e = spec.anchors[i];
    const std::string key = "anchors[" + std::to_string(i) + "]";
    const bool geo = !std::isnan(e.latitude_deg) && !std::isnan(e.longitude_deg);
    const bool metric = !std::isnan(e.x_m) && !std::isnan(e.y_m);
    CheckConfig(geo != metric, file.string(), key, "give either latitude_deg and longitude_deg or x_m and y_m");
    Anchor a;
    a.position_m = geo ? frame.ToMap({e.latitude_deg, e.longitude_deg}) : Eigen::Vector2d(e.x_m, e.y_m);
    a.sigma_m = e.sigma_m;
    a.landmark_id = e.landmark_id;
    a.name = e.name.empty() ? key : e.name;
    out.push_back(a);
  }
  return result;
}

void CheckAnchorIds(const std::vector<Anchor>& anchors, const LandmarkMap& v1, const std::string& source) {
  std::set<int> ids;
  for (const Landmark& l : v1) ids.insert(l.id);
  for (const Anchor& a : anchors) {
    if (a.landmark_id >= 0 && !ids.count(a.landmark_id))
      throw InputError(source + ": anchor '" + a.name + "' names landmark_id " + std::to_string(a.landmark_id) +
                       ", which is not in the v1 map (" + std::to_string(v1.size()) + " landmarks)");
  }
}

std::vector<Anchor> SpreadAnchors(const std::vector<Anchor>& anchors, int count) {
  if (count >= static_cast<int>(anchors.size())) return anchors;
  std::vector<Anchor> out;
  std::vector<double> distance(anchors.size(), 1e300);  // to the nearest chosen anchor
  for (size_t next = 0; static_cast<int>(out.size()) < count;) {
    out.push_back(anchors[next]);
    for (size_t i = 0; i < anchors.size(); ++i)
      distance[i] = std::min(distance[i], (anchors[i].position_m - anchors[next].position_m).norm());
    next = static_cast<size_t>(std::max_element(distance.begin(), distance.end()) - distance.begin());
  }
  return out;
}

}  // namespace sws::mapping
