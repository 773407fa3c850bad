#include "worlds/pedestrians.h"

#include <fmt/format.h>

#include <cmath>

namespace sws::worlds {
namespace {

double PolylineLength(const std::vector<Eigen::Vector2d>& path) {
  double len = 0;
  for (size_t k = 0; k < path.size(); ++k) len += (path[(k + 1) % path.size()] - path[k]).norm();
  return len;
}

bool Clear(const World& world, const Eigen::Vector2d& p, double radius) {
  for (const Pole& q : world.poles) {
    if ((q.position - p).norm() < q.radius_m + radius + 0.3) return false;
  }
  for (const Distractor& d : world.distractors) {
    if (d.type == DistractorType::kBench && (d.position - p).norm() < radius + 1.2) return false;
  }
  return true;
}

SceneBody PedestrianBody(const World& world, const Pedestrian& p, RandomStream& random) {
  static const char* kClothes[] = {"cloth_red", "cloth_blue", "cloth_dark", "cloth_green", "cloth_tan"};
  SceneBody body;
  body.name = fmt::format("pedestrian_{:03d}", p.id);
  const Eigen::Vector2d xy = p.PositionAt(0.0);
  body.position = {xy.x(), xy.y(), world.SurfaceElevation(xy)};
  body.yaw_rad = p.walking ? p.HeadingAt(0.0) : random.Uniform(-M_PI, M_PI);
  auto capsule = [&](const std::string& part, double z0, double z1, double r, const char* material) {
    SceneGeom g;
    g.name = body.name + "_" + part;
    g.shape = GeomShape::kCapsule;
    g.group = kGroupPedestrian;
    g.material = material;
    g.position = {0, 0, (z0 + z1) / 2};
    g.size = {r, std::max(0.01, (z1 - z0) / 2 - r), 0};
    body.geoms.push_back(g);
  };
  capsule("legs", 0.0, 0.9, 0.11, "cloth_dark");
  capsule("torso", 0.85, p.height_m - 0.2, p.radius_m, kClothes[random.UniformInt(0, 4)]);
  SceneGeom head;
  head.name = body.name + "_head";
  head.shape = GeomShape::kSphere;
  head.group = kGroupPedestrian;
  head.material = "skin";
  head.position = {0, 0, p.height_m - 0.11};
  head.size = {0.11, 0, 0};
  body.geoms.push_back(head);
  return body;
}

}  // namespace

std::vector<Eigen::Vector2d> OffsetPolygon(const std::vector<Eigen::Vector2d>& polygon, double distance_m) {
  std::vector<Eigen::Vector2d> out;
  const size_t n = polygon.size();
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d prev = polygon[(k + n - 1) % n], cur = polygon[k], next = polygon[(k + 1) % n];
    const Eigen::Vector2d d1 = (cur - prev).normalized(), d2 = (next - cur).normalized();
    const Eigen::Vector2d n1(-d1.y(), d1.x()), n2(-d2.y(), d2.x());
    out.push_back(cur + (n1 + n2) * (distance_m / (1.0 + n1.dot(n2))));
  }
  return out;
}

void PlacePedestrians(World& world, RandomStream& random) {
  // A standing person's least distance from the loop's drive line: the route driver's dodge
  // (up to 0.7 m) then passes on one side (lehigh_loop's placement beside the path keeps 0.6-1.2).
  constexpr double kLoopPassageM = 0.6;
  const PedestriansSpec& spec = world.spec.pedestrians;
  const bool on_loop = world.spec.poles.placement == "loop";
  const double half_path = world.spec.loop.polygon_m.empty() ? 0.0 : world.spec.loop.path_width_m / 2;
  auto make = [&](bool walking) {
    Pedestrian p;
    p.id = static_cast<int>(world.pedestrians.size());
    p.walking = walking;
    p.radius_m = random.Uniform(0.17, 0.24);
    p.height_m = random.Uniform(1.55, 1.90);
    return p;
  };

  for (int n = 0, attempts = 0; n < spec.standing && attempts < 100 * spec.standing; ++attempts) {
    Pedestrian p = make(false);
    Eigen::Vector2d xy;
    if (on_loop) {
      const double s = random.Uniform(0.0, world.loop_length_m);
      const Eigen::Vector2d t = world.LoopTangent(s), left(-t.y(), t.x());
      // Beside the path, mostly towards the buildings, where people wait and talk.
      const double lateral = half_path + (random.Bernoulli(0.7) ? random.Uniform(0.7, 1.2) : -random.Uniform(0.6, 0.9));
      xy = world.LoopPoint(s) + left * lateral;
      if (half_path == 0.0 && !world.BlockAt(xy)) continue;  // not in the street
    } else {
      const CurbSide& c = world.curb_sides[random.UniformInt(0, world.curb_sides.size() - 1)];
      xy = c.start + c.Direction() * random.Uniform(0.0, c.Length()) +
           c.inward * random.Uniform(1.0, world.spec.grid.sidewalk_width_m - 0.3);
    }
    // Anywhere but on the loop's drive line: two people standing on it with a pole beside them
    // left city world 1006's trike no way past; one placed beside the path just before a corner
    // stood 0.3 m from the path after it (lehigh_loop world 28).
    if (!world.loop.empty() && world.NearestOnLoop(xy).second < kLoopPassageM) continue;
    if (!Clear(world, xy, p.radius_m)) continue;
    p.path = {xy};
    world.pedestrians.push_back(p);
    world.distractors.push_back({DistractorType::kStandingPedestrian, xy, -1});
    ++n;
  }

  for (int n = 0; n < spec.walking; ++n) {
    Pedestrian p = make(true);
    if (on_loop) {
      p.path = OffsetPolygon(world.loop, half_path + random.Uniform(-0.5, 0.9));
    } else {
      const Block& b = world.blocks[random.UniformInt(0, world.blocks.size() - 1)];
      const double inset = random.Uniform(1.0, world.spec.grid.sidewalk_width_m - 0.5);
      const Eigen::Vector2d lo = b.curb_box.min() + Eigen::Vector2d(inset, inset);
      const Eigen::Vector2d hi = b.curb_box.max() - Eigen::Vector2d(inset, inset);
      p.path = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    }
    p.path_length_m = PolylineLength(p.path);
    p.start_s_m = random.Uniform(0.0, p.path_length_m);
    p.speed_mps = random.Uniform(spec.speed_min_mps, spec.speed_max_mps) * (random.Bernoulli(0.5) ? 1 : -1);
    world.pedestrians.push_back(p);
    world.distractors.push_back({DistractorType::kWalkingPedestrian, p.PositionAt(0.0), -1});
  }

  RandomStream looks = random.Derive("looks");
  for (const Pedestrian& p : world.pedestrians) world.bodies.push_back(PedestrianBody(world, p, looks));
}

}  // namespace sws::worlds
