#include "stack/mapping/annotations_file.h"

#include <fmt/format.h>

#include <cmath>

#include "stack/common/config.h"
#include "stack/common/error.h"

namespace sws::mapping {

namespace {

constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
const Range kSpeedRange{0.05, 5.0};     // m/s; a wheelchair route's limits
const Range kRadiusRange{0.1, 1000.0};  // m

// One position: map-frame metres or WGS84 degrees, never both.
struct PointEntry {
  double x_m = kUnset, y_m = kUnset, latitude_deg = kUnset, longitude_deg = kUnset;  // NaN: absent

  template <class A>
  void Visit(A& a) {
    a("x_m", x_m, {-1e7, 1e7});
    a("y_m", y_m, {-1e7, 1e7});
    a("latitude_deg", latitude_deg, {-90.0, 90.0});
    a("longitude_deg", longitude_deg, {-180.0, 180.0});
  }
};

struct CrossingEntry {
  std::string name, street;
  PointEntry from, to;
  bool stop = true;
  double speed_limit_mps = kUnset;

  template <class A>
  void Visit(A& a) {
    a("name", name);
    a.Required("from", from);
    a.Required("to", to);
    a("stop", stop);
    a("speed_limit_mps", speed_limit_mps, kSpeedRange);
    a("street", street);
  }
};

struct RemovalEntry {
  std::string name;
  PointEntry at;
  double radius_m = 5.0;

  template <class A>
  void Visit(A& a) {
    a("name", name);
    a.Required("at", at);
    a("radius_m", radius_m, kRadiusRange);
  }
};

struct StretchEntry {
  std::string name, street;
  std::vector<PointEntry> points;
  double radius_m = 2.0;
  double speed_limit_mps = kUnset;
  bool stop = false, closed = false;

  template <class A>
  void Visit(A& a) {
    a("name", name);
    a.Required("points", points);
    a("radius_m", radius_m, kRadiusRange);
    a("speed_limit_mps", speed_limit_mps, kSpeedRange);
    a("stop", stop);
    a("closed", closed);
    a("street", street);
  }
};

struct AnnotationsFileSpec {
  std::vector<CrossingEntry> crossings;
  std::vector<RemovalEntry> remove_crossings;
  std::vector<StretchEntry> stretches;

  template <class A>
  void Visit(A& a) {
    a("crossings", crossings);
    a("remove_crossings", remove_crossings);
    a("stretches", stretches);
  }
};

// "crossings[2] 'Vine Street'" or "crossings[2]".
std::string EntryName(const std::string& list, size_t i, const std::string& name) {
  const std::string key = fmt::format("{}[{}]", list, i);
  return name.empty() ? key : fmt::format("{} '{}'", key, name);
}

Eigen::Vector2d ToMap(const PointEntry& p, const MapFrame& frame, const std::string& source, const std::string& key) {
  const bool metric = !std::isnan(p.x_m) && !std::isnan(p.y_m);
  const bool geo = !std::isnan(p.latitude_deg) && !std::isnan(p.longitude_deg);
  const bool partial = (std::isnan(p.x_m) != std::isnan(p.y_m)) || (std::isnan(p.latitude_deg) != std::isnan(p.longitude_deg));
  CheckConfig(metric != geo && !partial, source, key, "give either x_m and y_m or latitude_deg and longitude_deg");
  return metric ? Eigen::Vector2d(p.x_m, p.y_m) : frame.ToMap({p.latitude_deg, p.longitude_deg});
}

RouteAnnotations Resolve(const AnnotationsFileSpec& spec, const std::string& source, const MapFrame& frame) {
  RouteAnnotations out;
  out.source = source;
  for (size_t i = 0; i < spec.crossings.size(); ++i) {
    const CrossingEntry& e = spec.crossings[i];
    const std::string key = EntryName("crossings", i, e.name);
    CrossingAnnotation c;
    c.name = e.name.empty() ? key : e.name;
    c.where = source + ": " + key;
    c.from_m = ToMap(e.from, frame, source, key + ".from");
    c.to_m = ToMap(e.to, frame, source, key + ".to");
    CheckConfig((c.to_m - c.from_m).norm() >= 0.5, source, key, "from and to are less than 0.5 m apart");
    c.stop = e.stop;
    c.speed_limit_mps = e.speed_limit_mps;
    c.street = e.street;
    out.crossings.push_back(c);
  }
  for (size_t i = 0; i < spec.remove_crossings.size(); ++i) {
    const RemovalEntry& e = spec.remove_crossings[i];
    const std::string key = EntryName("remove_crossings", i, e.name);
    CrossingRemoval r;
    r.name = e.name.empty() ? key : e.name;
    r.where = source + ": " + key;
    r.at_m = ToMap(e.at, frame, source, key + ".at");
    r.radius_m = e.radius_m;
    out.removals.push_back(r);
  }
  for (size_t i = 0; i < spec.stretches.size(); ++i) {
    const StretchEntry& e = spec.stretches[i];
    const std::string key = EntryName("stretches", i, e.name);
    StretchAnnotation s;
    s.name = e.name.empty() ? key : e.name;
    s.where = source + ": " + key;
    CheckConfig(!e.points.empty(), source, key + ".points", "give at least one point");
    for (size_t k = 0; k < e.points.size(); ++k)
      s.points_m.push_back(ToMap(e.points[k], frame, source, fmt::format("{}.points[{}]", key, k)));
    s.radius_m = e.radius_m;
    s.speed_limit_mps = e.speed_limit_mps;
    s.stop = e.stop;
    s.closed = e.closed;
    s.street = e.street;
    CheckConfig(!std::isnan(s.speed_limit_mps) || s.stop || s.closed || !s.street.empty(), source, key,
                "sets nothing (give speed_limit_mps, stop: true, closed: true or street)");
    out.stretches.push_back(s);
  }
  return out;
}

}  // namespace

RouteAnnotations LoadRouteAnnotations(const std::filesystem::path& file, const MapFrame& frame) {
  return Resolve(LoadConfigFile<AnnotationsFileSpec>(file), file.string(), frame);
}

RouteAnnotations ParseRouteAnnotations(std::string_view yaml, const std::string& source, const MapFrame& frame) {
  AnnotationsFileSpec spec;
  ConfigReader::Parse(yaml, source).ReadInto(spec);
  return Resolve(spec, source, frame);
}

}  // namespace sws::mapping
