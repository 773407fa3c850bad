#include "sim/render/world_views.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/model/model_loader.h"
#include "sim/render/offscreen_renderer.h"
#include "stack/common/error.h"
#include "worlds/mjcf_writer.h"
#include "worlds/scene_geom.h"

namespace sws::sim {
namespace {

using worlds::PoleType;

Rgba PoleColor(PoleType t) {
  switch (t) {
    case PoleType::kTree: return {0.10f, 0.75f, 0.15f, 1};
    case PoleType::kParkingMeter: return {0.15f, 0.45f, 1.00f, 1};
    case PoleType::kLampPost: return {0.85f, 0.15f, 0.85f, 1};
    case PoleType::kStreetSign: return {1.00f, 0.60f, 0.05f, 1};
    case PoleType::kFireHydrant: return {0.95f, 0.10f, 0.10f, 1};
  }
  return {1, 1, 1, 1};
}

const char* PoleLabel(PoleType t) {
  switch (t) {
    case PoleType::kTree: return "street tree";
    case PoleType::kParkingMeter: return "parking meter";
    case PoleType::kLampPost: return "lamp post";
    case PoleType::kStreetSign: return "street sign";
    case PoleType::kFireHydrant: return "fire hydrant";
  }
  return "";
}

constexpr Rgba kRoute = {0.10f, 0.85f, 0.25f, 0.95f};
constexpr Rgba kClosed = {0.95f, 0.15f, 0.10f, 0.95f};
constexpr Rgba kStop = {0.90f, 0.05f, 0.05f, 1};
constexpr Rgba kDestination = {1.00f, 0.90f, 0.10f, 1};

Eigen::Vector3d OnSurface(const worlds::World& w, const Eigen::Vector2d& xy, double lift) {
  return {xy.x(), xy.y(), w.SurfaceElevation(xy) + lift};
}

Overlay TopOverlay(const worlds::World& w, double metres_per_pixel) {
  Overlay o;
  const double mpp = metres_per_pixel;
  for (const worlds::Pole& p : w.poles) {
    o.markers.push_back({Marker::Shape::kDisc, OnSurface(w, p.position, p.height_m + 0.3), std::max(p.radius_m, 4.5 * mpp), 0.05,
                         PoleColor(p.type), ""});
  }
  const worlds::RouteNetwork& r = w.route;
  for (const worlds::RouteEdge& e : r.edges) {
    if (e.from > e.to) continue;  // one line per pair of directed edges
    o.lines.push_back({{OnSurface(w, r.nodes[e.from].position, 0.3), OnSurface(w, r.nodes[e.to].position, 0.3)},
                       std::max(0.4, 3.0 * mpp), e.closed ? kClosed : kRoute});
  }
  for (const worlds::Crossing& c : w.crossings) {
    o.markers.push_back({Marker::Shape::kBox, OnSurface(w, c.from_curb, 0.5), 3.5 * mpp, 0.1, kStop, ""});
  }
  for (const worlds::Destination& d : r.destinations) {
    o.markers.push_back({Marker::Shape::kSphere, OnSurface(w, d.position, 0.6), 6.0 * mpp, 0.1, kDestination,
                         std::to_string(d.number)});
  }
  // Destination names go in the caption, three to a line, so labels never crowd the map.
  std::string names;
  for (size_t i = 0; i < r.destinations.size(); ++i) {
    names += fmt::format("{}{} {}", i % 3 == 0 ? "\n" : ",  ", r.destinations[i].number, r.destinations[i].name);
  }
  o.legend.title = w.spec.name;
  for (PoleType t : worlds::kPoleTypes) {
    int n = 0;
    for (const worlds::Pole& p : w.poles) n += p.type == t;
    o.legend.entries.push_back({fmt::format("{} ({})", PoleLabel(t), n), PoleColor(t)});
  }
  o.legend.entries.push_back({"route network", kRoute});
  o.legend.entries.push_back({"closed edge", kClosed});
  o.legend.entries.push_back({"stop: street crossing", kStop});
  o.legend.entries.push_back({"destination", kDestination});
  o.caption = fmt::format("{} seed {}: loop {:.0f} m, {} poles, {} crossings, max grade {:.1f} %, {:.2f} m/px, north up{}",
                          w.spec.name, w.seed, w.loop_length_m, w.poles.size(), w.crossings.size(), 100 * w.MaxGrade(), mpp,
                          names);
  return o;
}

}  // namespace

Image RenderWorldView(const worlds::World& world, const WorldViewOptions& options) {
  if (options.view != "top" && options.view != "street") {
    throw InputError(fmt::format("--view: '{}' is not one of: top, street", options.view));
  }
  if (options.frame != "loop" && options.frame != "world") {
    throw InputError(fmt::format("--frame: '{}' is not one of: loop, world", options.frame));
  }
  if (options.street_loop_fraction < 0 || options.street_loop_fraction >= 1) {
    throw InputError(fmt::format("--at: {} is not in [0, 1)", options.street_loop_fraction));
  }
  LoadedModel loaded = LoadModelFromString(worlds::WorldToMjcf(world), world.spec.name + ".xml");
  mjModel* m = loaded.model.get();
  DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  OffscreenRenderer renderer(m, options.width, options.height);

  if (options.view == "top") {
    // Frame the loop with a margin, or the whole world.
    worlds::AlignedBox2d frame = world.bounds;
    if (options.frame == "loop") {
      worlds::AlignedBox2d around;
      for (const Eigen::Vector2d& q : world.loop) around.extend(q);
      frame = worlds::AlignedBox2d(around.min().array() - 45.0, around.max().array() + 45.0).intersection(world.bounds);
    }
    const Eigen::Vector2d c = frame.center(), size = frame.sizes();
    const double aspect = static_cast<double>(options.width) / options.height;
    const double view_height = 1.02 * std::max(size.y(), size.x() / aspect);
    const CameraView view = TopDownView({c.x(), c.y(), world.terrain.Elevation(c)}, view_height, 80.0);
    RenderOptions ro;
    ro.geom_groups[worlds::kGroupVegetation] = false;  // canopies would hide the trunks
    return renderer.Render(*d, view, TopOverlay(world, view_height / options.height), ro);
  }

  // Street view: eye height of a walking person, a few metres behind a point on the loop.
  const double s = options.street_loop_fraction * world.loop_length_m;
  const Eigen::Vector2d p = world.LoopPoint(s), t = world.LoopTangent(s);
  const Eigen::Vector3d eye = OnSurface(world, p - t * 4.0, 1.6);
  const Eigen::Vector3d target = OnSurface(world, p + t * 14.0, 1.2);
  const Eigen::Vector3d f = target - eye;
  CameraView view;
  view.lookat = target;
  view.distance_m = f.norm();
  view.azimuth_deg = std::atan2(f.y(), f.x()) * 180 / M_PI;
  view.elevation_deg = std::asin(f.z() / f.norm()) * 180 / M_PI;
  view.fovy_deg = 60;
  view.znear_m = 0.1;
  view.zfar_m = 600;
  Overlay o;
  o.caption = fmt::format("{} seed {}: {:.0f} m along the loop, heading {:.0f} deg",
                          world.spec.name, world.seed, s, view.azimuth_deg);
  RenderOptions ro;
  ro.shadows = true;
  return renderer.Render(*d, view, o, ro);
}

}  // namespace sws::sim
