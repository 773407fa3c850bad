#include "worlds/world_files.h"

#include <cmath>
#include <fmt/format.h>
#include <set>

#include "stack/io/route_geojson.h"
#include "stack/common/random.h"
#include "stack/common/version.h"
#include "stack/io/geojson.h"
#include "stack/common/rounding.h"

namespace sws::worlds {
namespace {

using Json = nlohmann::ordered_json;


}  // namespace

int GeomCount(const World& world) {
  int n = static_cast<int>(world.geoms.size());
  for (const SceneBody& b : world.bodies) n += static_cast<int>(b.geoms.size());
  return n;
}

Json LandmarksGeoJson(const World& world) {
  Json features = Json::array();
  for (const Pole& p : world.poles) {
    features.push_back(io::GeoJsonPoint(world.frame, p.position,
                                        {{"id", p.id},
                                         {"type", PoleTypeName(p.type)},
                                         {"radius_m", RoundTo(p.radius_m, 1e-4)},
                                         {"height_m", RoundTo(p.height_m, 1e-4)},
                                         {"x_m", RoundTo(p.position.x(), 1e-4)},
                                         {"y_m", RoundTo(p.position.y(), 1e-4)},
                                         {"base_elevation_m", RoundTo(p.base_elevation_m, 1e-4)},
                                         {"surface", p.surface},
                                         {"bagged", p.bagged},
                                         {"bike_chained", p.bike_chained}}));
  }
  return io::GeoJsonCollection(world.frame, std::move(features),
                               {{"name", world.spec.name}, {"seed", world.seed}, {"kind", "ground_truth_landmarks"}});
}

Json DistractorsGeoJson(const World& world) {
  Json features = Json::array();
  for (const Distractor& d : world.distractors) {
    features.push_back(io::GeoJsonPoint(world.frame, d.position,
                                        {{"type", DistractorTypeName(d.type)},
                                         {"x_m", RoundTo(d.position.x(), 1e-4)},
                                         {"y_m", RoundTo(d.position.y(), 1e-4)},
                                         {"pole_id", d.pole_id}}));
  }
  return io::GeoJsonCollection(world.frame, std::move(features),
                               {{"name", world.spec.name}, {"seed", world.seed}, {"kind", "ground_truth_distractors"}});
}

std::string AnchorsYaml(const World& world) {
  const AnchorsSpec& spec = world.spec.anchors;
  RandomStream random(world.seed, "anchors");
  std::string out = fmt::format(
      "# Satellite-tagged landmarks for the map refinement (paper section 4.3): the tree or lamp post\n"
      "# nearest each block corner the loop passes and nearest every {} m of the loop between them\n"
      "# (0: corners only), its position perturbed like a click on a satellite image (sigma {} m per\n"
      "# axis). Written by `sws world generate`; truth_pole_id is for evaluation only.\n"
      "world: {}\nseed: {}\nanchors:\n",
      spec.spacing_m, spec.sigma_m, world.spec.name, world.seed);
  std::set<int> used;
  int count = 0;
  // The tree or lamp post (what one can click on a satellite image: crowns, shadows) nearest
  // `at` within reach_m, not yet tagged, neither chained nor bagged.
  const auto tag = [&](const Eigen::Vector2d& at, double reach_m, const std::string& place) {
    const Pole* best = nullptr;
    for (const Pole& p : world.poles) {
      const double d = (p.position - at).norm();
      const bool visible_from_above = p.type == PoleType::kTree || p.type == PoleType::kLampPost;
      if (d < reach_m && visible_from_above && !used.count(p.id) && !p.bike_chained && !p.bagged &&
          (!best || d < (best->position - at).norm()))
        best = &p;
    }
    if (!best) return;
    used.insert(best->id);
    const Eigen::Vector2d clicked = best->position + Eigen::Vector2d(random.Normal(0, spec.sigma_m), random.Normal(0, spec.sigma_m));
    const LatLon ll = world.frame.ToGeographic(clicked);
    out += fmt::format(
        "  - name: \"{}, {} {}\"\n    latitude_deg: {:.9f}\n    longitude_deg: {:.9f}\n"
        "    sigma_m: {}\n    truth_pole_id: {}\n",
        place, PoleTypeName(best->type), best->id, ll.latitude_deg, ll.longitude_deg, spec.sigma_m, best->id);
    ++count;
  };
  for (const Block& b : world.blocks) {
    const Eigen::Vector2d lo = b.curb_box.min(), hi = b.curb_box.max();
    for (const Eigen::Vector2d& corner : {lo, Eigen::Vector2d(hi.x(), lo.y()), hi, Eigen::Vector2d(lo.x(), hi.y())}) {
      if (world.loop.empty() || world.NearestOnLoop(corner).second > 4.0) continue;
      tag(corner, 15.0, fmt::format("block {},{} corner", b.column, b.row));
    }
  }
  if (spec.spacing_m > 0 && !world.loop.empty()) {
    const int stations = static_cast<int>(std::floor(world.loop_length_m / spec.spacing_m));
    for (int i = 0; i < stations; ++i) {
      const double s = (i + 0.5) * spec.spacing_m;
      tag(world.LoopPoint(s), spec.spacing_m / 2, fmt::format("loop at {:.0f} m", s));
    }
  }
  if (count == 0) out += "  []\n";
  return out;
}

Json RouteGeoJson(const World& world) {
  const RouteNetwork& r = world.route;
  Json features = Json::array();
  for (const RouteNode& n : r.nodes) features.push_back(io::RouteNodeFeature(world.frame, n.id, n.position, n.elevation_m));
  for (const RouteEdge& e : r.edges)
    features.push_back(io::RouteEdgeFeature(world.frame, r.nodes[e.from].position, r.nodes[e.to].position,
                                            {e.from, e.to, e.length_m, e.speed_limit_mps, e.stop, e.weight_s, e.closed, e.street}));
  for (const Destination& d : r.destinations) {
    features.push_back(io::GeoJsonPoint(world.frame, d.position,
                                        {{"feature", "destination"},
                                         {"number", d.number},
                                         {"name", d.name},
                                         {"node", d.node},
                                         {"x_m", RoundTo(d.position.x(), 1e-4)},
                                         {"y_m", RoundTo(d.position.y(), 1e-4)}}));
  }
  std::vector<Eigen::Vector2d> loop = world.loop;
  loop.push_back(world.loop.front());
  features.push_back(io::GeoJsonLineString(world.frame, loop, {{"feature", "loop"}, {"length_m", RoundTo(world.loop_length_m, 1e-4)}}));
  return io::GeoJsonCollection(world.frame, std::move(features),
                               {{"name", world.spec.name}, {"seed", world.seed}, {"kind", "ground_truth_route_network"}});
}

Json WorldSummary(const World& world) {
  Json by_type = Json::object();
  for (PoleType t : kPoleTypes) by_type[PoleTypeName(t)] = 0;
  int near_loop = 0;
  for (const Pole& p : world.poles) {
    by_type[PoleTypeName(p.type)] = by_type[PoleTypeName(p.type)].get<int>() + 1;
    near_loop += world.NearestOnLoop(p.position).second <= 8.0;
  }
  Json distractors = Json::object();
  for (DistractorType t : kDistractorTypes) distractors[DistractorTypeName(t)] = 0;
  for (const Distractor& d : world.distractors) {
    distractors[DistractorTypeName(d.type)] = distractors[DistractorTypeName(d.type)].get<int>() + 1;
  }
  int closed = 0, stops = 0;
  for (const RouteEdge& e : world.route.edges) {
    closed += e.closed;
    stops += e.stop;
  }
  Json summary;
  summary["name"] = world.spec.name;
  summary["seed"] = world.seed;
  summary["generator_version"] = kVersion;
  summary["loop_length_m"] = RoundTo(world.loop_length_m, 0.01);
  summary["landmark_count"] = world.poles.size();
  summary["landmark_count_by_type"] = by_type;
  summary["landmarks_within_8m_of_loop"] = near_loop;
  summary["max_grade"] = RoundTo(world.MaxGrade(), 1e-6);
  summary["crossing_count"] = world.crossings.size();
  summary["destination_count"] = world.route.destinations.size();
  summary["geom_count"] = GeomCount(world);
  summary["distractor_count_by_type"] = distractors;
  summary["block_count"] = world.blocks.size();
  summary["building_count"] = world.buildings.size();
  summary["pedestrian_count"] = world.pedestrians.size();
  summary["route_node_count"] = world.route.nodes.size();
  summary["route_edge_count"] = world.route.edges.size();
  summary["route_stop_edge_count"] = stops;
  summary["route_closed_edge_count"] = closed;
  summary["bounds_m"] = {{"min_x", RoundTo(world.bounds.min().x(), 1e-4)}, {"min_y", RoundTo(world.bounds.min().y(), 1e-4)},
                         {"max_x", RoundTo(world.bounds.max().x(), 1e-4)}, {"max_y", RoundTo(world.bounds.max().y(), 1e-4)}};
  summary["map_frame"] = {{"utm_zone", world.frame.utm_zone()},
                          {"hemisphere", world.frame.north() ? "N" : "S"},
                          {"utm_epsg", world.frame.EpsgCode()},
                          {"origin_latitude_deg", world.frame.origin().latitude_deg},
                          {"origin_longitude_deg", world.frame.origin().longitude_deg},
                          {"origin_easting_m", world.frame.origin_easting_m()},
                          {"origin_northing_m", world.frame.origin_northing_m()}};
  summary["spec"] = JsonArchive::ToJson(world.spec);
  return summary;
}

}  // namespace sws::worlds
