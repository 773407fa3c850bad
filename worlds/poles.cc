#include "worlds/poles.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sws::worlds {
namespace {

const PoleTypeSpec& TypeSpec(const PolesSpec& spec, PoleType type) {
  switch (type) {
    case PoleType::kTree: return spec.tree;
    case PoleType::kParkingMeter: return spec.parking_meter;
    case PoleType::kLampPost: return spec.lamp_post;
    case PoleType::kStreetSign: return spec.street_sign;
    case PoleType::kFireHydrant: return spec.fire_hydrant;
  }
  return spec.tree;
}

const char* Surface(PoleType type) {
  switch (type) {
    case PoleType::kTree: return "bark";
    case PoleType::kParkingMeter: return "painted_metal";
    case PoleType::kLampPost: return "dark_metal";  // low albedo: broke the paper's segmentation
    case PoleType::kStreetSign: return "galvanized";
    case PoleType::kFireHydrant: return "red_paint";
  }
  return "bark";
}

// A straight run along which poles stand: a curb side or an edge of a custom loop path.
struct Run {
  Eigen::Vector2d start, dir, inward;
  double begin_s, end_s;  // usable stretch
  int curb_side;
};

class PolePlacer {
 public:
  PolePlacer(World& world, RandomStream& random) : world_(world), random_(random), spec_(world.spec.poles) {}

  void Place(const std::vector<Run>& runs) {
    // Order matters only where poles compete for space: the rarer, rule-bound ones go first.
    for (PoleType type : {PoleType::kStreetSign, PoleType::kFireHydrant, PoleType::kLampPost,
                          PoleType::kParkingMeter, PoleType::kTree}) {
      RandomStream stream = random_.Derive(PoleTypeName(type));
      const PoleTypeSpec& t = TypeSpec(spec_, type);
      // Exactly round(side_fraction * runs) runs carry this type, chosen at random.
      std::vector<size_t> order(runs.size());
      for (size_t i = 0; i < order.size(); ++i) order[i] = i;
      for (size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[stream.UniformInt(0, i - 1)]);
      order.resize(static_cast<size_t>(std::lround(t.side_fraction * runs.size())));
      std::sort(order.begin(), order.end());
      for (size_t index : order) {
        const Run& run = runs[index];
        if (type == PoleType::kStreetSign) {
          TryPlace(type, run, run.begin_s + stream.Uniform(0.0, t.spacing_m), stream);
          TryPlace(type, run, run.end_s - stream.Uniform(0.0, t.spacing_m), stream);
          continue;
        }
        for (double s = run.begin_s + stream.Uniform(0.0, t.spacing_m); s <= run.end_s;
             s += std::max(1.0, stream.Normal(t.spacing_m, t.spacing_jitter_m))) {
          if (!TryPlace(type, run, s, stream) && type == PoleType::kTree) TryPlace(type, run, s + 1.0, stream);
        }
      }
    }
  }

 private:
  bool TryPlace(PoleType type, const Run& run, double s, RandomStream& stream) {
    if (s < run.begin_s || s > run.end_s) return false;
    const PoleTypeSpec& t = TypeSpec(spec_, type);
    Pole p;
    p.type = type;
    p.radius_m = stream.Uniform(t.radius_min_m, t.radius_max_m);
    p.height_m = stream.Uniform(t.height_min_m, t.height_max_m);
    p.position = run.start + run.dir * s + run.inward * t.inset_m;
    for (const Pole& q : world_.poles) {
      if ((q.position - p.position).norm() < q.radius_m + p.radius_m + spec_.min_gap_m) return false;
    }
    p.id = static_cast<int>(world_.poles.size());
    p.base_elevation_m = world_.SurfaceElevation(p.position);
    p.surface = Surface(type);
    p.curb_side = run.curb_side;
    if (type == PoleType::kTree) {
      p.crown_radius_m = stream.Uniform(1.8, 3.2);
      p.crown_half_height_m = stream.Uniform(1.5, 2.5);
    }
    world_.poles.push_back(p);
    return true;
  }

  World& world_;
  RandomStream& random_;
  const PolesSpec& spec_;
};

std::vector<Run> CurbRuns(const World& world) {
  const double clear = world.spec.grid.sidewalk_width_m + 1.0;  // keep corners open for turning
  std::vector<Run> runs;
  for (size_t i = 0; i < world.curb_sides.size(); ++i) {
    const CurbSide& c = world.curb_sides[i];
    if (world.spec.poles.placement == "loop" && !c.on_loop) continue;
    runs.push_back({c.start, c.Direction(), c.inward, clear, c.Length() - clear, static_cast<int>(i)});
  }
  return runs;
}

// Both sides of every edge of a custom loop, measured from the path's edge.
std::vector<Run> PathRuns(const World& world) {
  const double half = world.spec.loop.path_width_m / 2;
  std::vector<Run> runs;
  for (size_t k = 0; k < world.loop.size(); ++k) {
    const Eigen::Vector2d a = world.loop[k], b = world.loop[(k + 1) % world.loop.size()];
    const Eigen::Vector2d dir = (b - a).normalized(), left(-dir.y(), dir.x());
    const double len = (b - a).norm();
    for (double side : {1.0, -1.0}) {
      runs.push_back({a + left * (side * half), dir, left * side, 2.0, len - 2.0, -1});
    }
  }
  return runs;
}

}  // namespace

void PlacePoles(World& world, RandomStream& random) {
  PolePlacer placer(world, random);
  placer.Place(world.spec.loop.polygon_m.empty() ? CurbRuns(world) : PathRuns(world));
}

void AppendPoleGeoms(const World& world, const Pole& p, std::vector<SceneGeom>& geoms) {
  const std::string id = fmt::format("pole_{:04d}", p.id);
  const Eigen::Vector3d base(p.position.x(), p.position.y(), p.base_elevation_m);
  // Facing: the street side of the pole's curb, or +x on custom paths.
  Eigen::Vector2d out = -Eigen::Vector2d::UnitY();
  if (p.curb_side >= 0) out = -world.curb_sides[p.curb_side].inward;
  const double yaw_out = std::atan2(out.y(), out.x());
  const Eigen::Vector3d out3(out.x(), out.y(), 0);
  switch (p.type) {
    case PoleType::kTree: {
      geoms.push_back(UprightCylinder(id + "_trunk", base, p.radius_m, p.height_m, kGroupLandmark, "bark"));
      const double r_xy = p.crown_radius_m, r_z = p.crown_half_height_m;
      SceneGeom crown;
      crown.name = id + "_crown";
      crown.shape = GeomShape::kEllipsoid;
      crown.group = kGroupVegetation;
      crown.material = "canopy";
      crown.position = base + Eigen::Vector3d(0, 0, p.height_m + r_z * 0.8);
      crown.size = {r_xy, r_xy, r_z};
      geoms.push_back(crown);
      geoms.push_back(UprightBox(id + "_pit", base + Eigen::Vector3d(0, 0, 0.004), {0.6, 0.6, 0.005}, yaw_out,
                                 kGroupMarking, "tree_pit"));
      break;
    }
    case PoleType::kParkingMeter: {
      const double head = 0.35;
      geoms.push_back(UprightCylinder(id + "_post", base, p.radius_m, p.height_m - head, kGroupLandmark, "painted_metal"));
      geoms.push_back(UprightBox(id + "_head", base + Eigen::Vector3d(0, 0, p.height_m - head / 2), {0.09, 0.12, head / 2},
                                 yaw_out, kGroupLandmark, "painted_metal"));
      break;
    }
    case PoleType::kLampPost: {
      geoms.push_back(UprightCylinder(id + "_post", base, p.radius_m, p.height_m, kGroupLandmark, "dark_metal"));
      SceneGeom arm;
      arm.name = id + "_arm";
      arm.shape = GeomShape::kCapsule;
      arm.group = kGroupLandmark;
      arm.material = "dark_metal";
      arm.position = base + Eigen::Vector3d(0, 0, p.height_m - 0.1) + out3 * 0.45;
      arm.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), out3);
      arm.size = {0.04, 0.45, 0};
      geoms.push_back(arm);
      geoms.push_back(UprightBox(id + "_lamp", base + Eigen::Vector3d(0, 0, p.height_m - 0.25) + out3 * 0.85,
                                 {0.18, 0.12, 0.1}, yaw_out, kGroupLandmark, "dark_metal"));
      break;
    }
    case PoleType::kStreetSign: {
      geoms.push_back(UprightCylinder(id + "_post", base, p.radius_m, p.height_m, kGroupLandmark, "galvanized"));
      // The plate faces along the street, its face across the sidewalk's direction of travel.
      geoms.push_back(UprightBox(id + "_plate", base + Eigen::Vector3d(0, 0, p.height_m - 0.35), {0.012, 0.3, 0.3},
                                 yaw_out + M_PI / 2, kGroupLandmark, "sign_face"));
      break;
    }
    case PoleType::kFireHydrant: {
      const double body = p.height_m * 0.82;
      geoms.push_back(UprightCylinder(id + "_body", base, p.radius_m, body, kGroupLandmark, "red_paint"));
      SceneGeom cap;
      cap.name = id + "_cap";
      cap.shape = GeomShape::kSphere;
      cap.group = kGroupLandmark;
      cap.material = "red_paint";
      cap.position = base + Eigen::Vector3d(0, 0, body);
      cap.size = {p.radius_m * 0.9, 0, 0};
      geoms.push_back(cap);
      SceneGeom nozzle;
      nozzle.name = id + "_nozzle";
      nozzle.shape = GeomShape::kCylinder;
      nozzle.group = kGroupLandmark;
      nozzle.material = "red_paint";
      nozzle.position = base + Eigen::Vector3d(0, 0, body * 0.7);
      nozzle.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(-out.y(), out.x(), 0));
      nozzle.size = {0.045, p.radius_m + 0.06, 0};
      geoms.push_back(nozzle);
      break;
    }
  }
}

}  // namespace sws::worlds
