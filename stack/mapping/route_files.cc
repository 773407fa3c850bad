#include "stack/io/route_geojson.h"
#include "stack/mapping/route_files.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "stack/common/error.h"
#include "stack/mapping/map_files.h"
#include "stack/common/rounding.h"

namespace sws::mapping {

namespace {


int StopEdgeCount(const RouteNetwork& route) {
  int n = 0;
  for (const RouteEdge& e : route.edges) n += e.stop ? 1 : 0;
  return n;
}

}  // namespace

io::Json RouteGeoJson(const MapFrame& frame, const RouteNetwork& route, const std::string& kind) {
  io::Json features = io::Json::array();
  for (const RouteNode& n : route.nodes) features.push_back(io::RouteNodeFeature(frame, n.id, n.position_m, n.elevation_m));
  for (const RouteEdge& e : route.edges)
    features.push_back(io::RouteEdgeFeature(frame, route.nodes[e.from].position_m, route.nodes[e.to].position_m,
                                            {e.from, e.to, e.length_m, e.speed_limit_mps, e.stop, e.weight_s, e.closed, e.street}));
  return io::GeoJsonCollection(frame, std::move(features),
                               {{"kind", kind},
                                {"closed_loop", route.closed_loop},
                                {"node_count", route.nodes.size()},
                                {"edge_count", route.edges.size()},
                                {"stop_edge_count", StopEdgeCount(route)}});
}

RouteNetworkFile ReadRouteGeoJson(const std::filesystem::path& file) {
  const io::Json j = ReadJsonFile(file);
  RouteNetworkFile out;
  try {
    out.origin = io::GeoJsonOrigin(j);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": no map frame in the collection's properties: " + e.what());
  }
  const io::Json& props = j["properties"];
  if (props.contains("kind") && props["kind"].is_string()) out.kind = props["kind"].get<std::string>();
  if (props.contains("closed_loop") && props["closed_loop"].is_boolean()) out.route.closed_loop = props["closed_loop"].get<bool>();
  if (!j.contains("features") || !j["features"].is_array()) throw InputError(file.string() + ": no 'features' array");

  std::vector<std::optional<RouteNode>> nodes;
  std::vector<RouteEdge> edges;
  std::vector<std::string> edge_where;
  int index = 0;
  for (const io::Json& f : j["features"]) {
    const std::string where = file.string() + ": features[" + std::to_string(index++) + "]";
    if (!f.is_object() || !f.contains("properties") || !f["properties"].is_object()) throw InputError(where + ": no properties");
    const io::Json& p = f["properties"];
    const auto number = [&](const char* key) {
      if (!p.contains(key) || !p[key].is_number()) throw InputError(where + ": properties." + key + " missing or not a number");
      return p[key].get<double>();
    };
    const auto integer = [&](const char* key) {
      if (!p.contains(key) || !p[key].is_number_integer()) throw InputError(where + ": properties." + key + " missing or not an integer");
      return p[key].get<int64_t>();
    };
    const auto boolean = [&](const char* key, bool fallback) {
      if (!p.contains(key)) return fallback;
      if (!p[key].is_boolean()) throw InputError(where + ": properties." + key + " is not true or false");
      return p[key].get<bool>();
    };
    if (p.contains("feature") && !p["feature"].is_string()) throw InputError(where + ": properties.feature is not a string");
    const std::string feature = p.value("feature", std::string());
    if (feature == "node") {
      const int64_t id = integer("id");
      if (id < 0 || id > 10'000'000) throw InputError(where + ": node id " + std::to_string(id) + " out of range");
      if (static_cast<size_t>(id) >= nodes.size()) nodes.resize(static_cast<size_t>(id) + 1);
      if (nodes[id]) throw InputError(where + ": node id " + std::to_string(id) + " appears twice");
      RouteNode n;
      n.id = static_cast<int>(id);
      n.position_m = {number("x_m"), number("y_m")};
      n.elevation_m = p.contains("z_m") ? number("z_m") : 0.0;
      nodes[id] = n;
    } else if (feature == "edge") {
      RouteEdge e;
      e.from = static_cast<int>(integer("from"));
      e.to = static_cast<int>(integer("to"));
      e.length_m = number("length_m");
      e.speed_limit_mps = number("speed_limit_mps");
      e.weight_s = number("weight_s");
      e.stop = boolean("stop", false);
      e.closed = boolean("closed", false);
      if (p.contains("street")) {
        if (!p["street"].is_string()) throw InputError(where + ": properties.street is not a string");
        e.street = p["street"].get<std::string>();
      }
      if (!(e.speed_limit_mps > 0)) throw InputError(where + ": speed_limit_mps must be positive");
      if (!(e.length_m >= 0) || !(e.weight_s >= 0)) throw InputError(where + ": length_m and weight_s must not be negative");
      edges.push_back(e);
      edge_where.push_back(where);
    }
  }
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i]) throw InputError(file.string() + ": node ids are not 0.." + std::to_string(nodes.size() - 1) + ": " + std::to_string(i) + " is missing");
    out.route.nodes.push_back(*nodes[i]);
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    const RouteEdge& e = edges[i];
    const auto n = static_cast<int>(out.route.nodes.size());
    if (e.from < 0 || e.from >= n || e.to < 0 || e.to >= n || e.from == e.to)
      throw InputError(edge_where[i] + ": edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) + " does not join two of the " +
                       std::to_string(n) + " nodes");
  }
  out.route.edges = std::move(edges);
  return out;
}

io::Json RouteSummaryJson(const RouteNetwork& route) {
  double length = 0.0;
  for (const RouteEdge& e : route.edges) length += e.length_m / 2;  // each stretch once each way
  io::Json crossings = io::Json::array();
  for (const RouteCrossing& x : route.crossings) {
    crossings.push_back({{"source", x.source},
                         {"name", x.name},
                         {"start_x_m", RoundTo(x.start_m.x(), 1e-4)},
                         {"start_y_m", RoundTo(x.start_m.y(), 1e-4)},
                         {"end_x_m", RoundTo(x.end_m.x(), 1e-4)},
                         {"end_y_m", RoundTo(x.end_m.y(), 1e-4)},
                         {"start_s_m", RoundTo(x.start_s_m, 1e-2)},
                         {"length_m", RoundTo(x.end_s_m - x.start_s_m, 1e-2)},
                         {"depth_m", std::isnan(x.depth_m) ? io::Json() : io::Json(RoundTo(x.depth_m, 1e-3))},
                         {"stop", x.stop},
                         {"speed_limit_mps", x.speed_limit_mps}});
  }
  return {{"nodes", route.nodes.size()},
          {"edges", route.edges.size()},
          {"stop_edges", StopEdgeCount(route)},
          {"closed_edges", std::count_if(route.edges.begin(), route.edges.end(), [](const RouteEdge& e) { return e.closed; })},
          {"closed_loop", route.closed_loop},
          {"length_m", RoundTo(length, 1e-2)},
          {"drive_length_m", RoundTo(route.drive_length_m, 1e-2)},
          {"suggested_crossings", route.suggested_crossings},
          {"removed_crossings", route.removed_crossings},
          {"annotated_crossings", route.annotated_crossings},
          {"annotated_edges", route.annotated_edges},
          {"crossings", crossings}};
}

}  // namespace sws::mapping
