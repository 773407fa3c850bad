#include "worlds/street_furniture.h"

#include <fmt/format.h>

#include <cmath>

namespace sws::worlds {
namespace {

bool ClearOfPoles(const World& world, const Eigen::Vector2d& p, double clearance) {
  for (const Pole& q : world.poles) {
    if ((q.position - p).norm() < q.radius_m + clearance) return false;
  }
  return true;
}

// Curb sides where furniture may go: the loop's, or all of them.
std::vector<int> FurnitureSides(const World& world) {
  std::vector<int> out;
  for (size_t i = 0; i < world.curb_sides.size(); ++i) {
    if (world.spec.poles.placement == "all" || world.curb_sides[i].on_loop) out.push_back(static_cast<int>(i));
  }
  return out;
}

void AddBench(World& world, const CurbSide& side, double s, int id) {
  const double sw = world.spec.grid.sidewalk_width_m;
  const Eigen::Vector2d dir = side.Direction();
  const Eigen::Vector2d c = side.start + dir * s + side.inward * (sw - 0.45);
  const double z = world.SurfaceElevation(c);
  const double yaw = std::atan2(dir.y(), dir.x());
  const Eigen::Vector3d in3(side.inward.x(), side.inward.y(), 0), d3(dir.x(), dir.y(), 0);
  const std::string n = fmt::format("bench_{:03d}", id);
  const Eigen::Vector3d base(c.x(), c.y(), z);
  world.geoms.push_back(UprightBox(n + "_seat", base + Eigen::Vector3d(0, 0, 0.44), {0.9, 0.22, 0.03}, yaw, kGroupStructure, "wood"));
  world.geoms.push_back(UprightBox(n + "_back", base + in3 * 0.2 + Eigen::Vector3d(0, 0, 0.7), {0.9, 0.03, 0.2}, yaw, kGroupStructure, "wood"));
  for (double e : {-0.8, 0.8}) {
    world.geoms.push_back(UprightBox(fmt::format("{}_leg{}", n, e < 0 ? 0 : 1), base + d3 * e + Eigen::Vector3d(0, 0, 0.21),
                                     {0.03, 0.22, 0.21}, yaw, kGroupStructure, "dark_metal"));
  }
  world.distractors.push_back({DistractorType::kBench, c, -1, yaw, 1.8, 0.5});
}

// A bike leaning on the sidewalk side of a pole, parallel to the curb.
void AddBike(World& world, const Pole& pole, int id) {
  const CurbSide& side = world.curb_sides[pole.curb_side];
  const Eigen::Vector2d dir = side.Direction();
  const Eigen::Vector2d c = pole.position + side.inward * (pole.radius_m + 0.08);
  const double z = world.SurfaceElevation(c);
  const Eigen::Vector3d base(c.x(), c.y(), z), d3(dir.x(), dir.y(), 0);
  const Eigen::Quaterniond wheel_axis = Eigen::Quaterniond::FromTwoVectors(
      Eigen::Vector3d::UnitZ(), Eigen::Vector3d(side.inward.x(), side.inward.y(), 0));
  const std::string n = fmt::format("bike_{:02d}", id);
  for (double e : {-0.52, 0.52}) {
    SceneGeom wheel;
    wheel.name = fmt::format("{}_wheel{}", n, e < 0 ? 0 : 1);
    wheel.shape = GeomShape::kCylinder;
    wheel.group = kGroupStructure;
    wheel.material = "rubber";
    wheel.position = base + d3 * e + Eigen::Vector3d(0, 0, 0.34);
    wheel.orientation = wheel_axis;
    wheel.size = {0.34, 0.02, 0};
    world.geoms.push_back(wheel);
  }
  auto tube = [&](const std::string& part, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r) {
    SceneGeom g;
    g.name = n + "_" + part;
    g.shape = GeomShape::kCapsule;
    g.group = kGroupStructure;
    g.material = "bike_frame";
    g.position = (a + b) / 2;
    g.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), (b - a).normalized());
    g.size = {r, (b - a).norm() / 2, 0};
    world.geoms.push_back(g);
  };
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d rear = base + d3 * -0.52 + up * 0.34, front = base + d3 * 0.52 + up * 0.34;
  const Eigen::Vector3d crank = base + d3 * -0.05 + up * 0.3, seat = base + d3 * -0.2 + up * 0.85;
  const Eigen::Vector3d head = base + d3 * 0.42 + up * 0.85;
  tube("down_tube", crank, head, 0.02);
  tube("seat_tube", crank, seat, 0.02);
  tube("top_tube", seat, head, 0.018);
  tube("chain_stay", crank, rear, 0.015);
  tube("fork", head, front, 0.018);
  SceneGeom bar;
  bar.name = n + "_handlebar";
  bar.shape = GeomShape::kCapsule;
  bar.group = kGroupStructure;
  bar.material = "dark_metal";
  bar.position = head + up * 0.12;
  bar.orientation = wheel_axis;
  bar.size = {0.015, 0.28, 0};
  world.geoms.push_back(bar);
  world.distractors.push_back({DistractorType::kBike, c, pole.id, std::atan2(dir.y(), dir.x()), 1.75, 0.6});
}

void AddBag(World& world, Pole& pole) {
  pole.bagged = true;
  const Eigen::Vector3d top(pole.position.x(), pole.position.y(), pole.base_elevation_m + pole.height_m - 0.2);
  world.geoms.push_back(UprightBox(fmt::format("pole_{:04d}_bag", pole.id), top, {0.16, 0.19, 0.26}, 0.0,
                                   kGroupStructure, "bag"));
  world.distractors.push_back({DistractorType::kBaggedMeter, pole.position, pole.id});
}

}  // namespace

void PlaceStreetFurniture(World& world, RandomStream& random) {
  const std::vector<int> sides = FurnitureSides(world);
  const SceneSpec& spec = world.spec.scene;
  const double clear = world.spec.grid.sidewalk_width_m + 2.0;
  int benches = 0;
  for (int attempt = 0; !sides.empty() && benches < spec.benches && attempt < 50 * spec.benches; ++attempt) {
    const CurbSide& side = world.curb_sides[sides[random.UniformInt(0, sides.size() - 1)]];
    if (side.Length() < 2 * clear + 2) continue;
    const double s = random.Uniform(clear, side.Length() - clear);
    const Eigen::Vector2d c = side.start + side.Direction() * s + side.inward * (world.spec.grid.sidewalk_width_m - 0.45);
    if (!ClearOfPoles(world, c, 1.2)) continue;
    AddBench(world, side, s, benches++);
  }

  // Bikes: chained to lamp posts first (the paper's missed landmark), then trees.
  std::vector<int> hosts;
  for (PoleType t : {PoleType::kLampPost, PoleType::kTree}) {
    std::vector<int> of_type;
    for (const Pole& p : world.poles) {
      if (p.type == t && p.curb_side >= 0) of_type.push_back(p.id);
    }
    for (size_t i = of_type.size(); i > 1; --i) std::swap(of_type[i - 1], of_type[random.UniformInt(0, i - 1)]);
    hosts.insert(hosts.end(), of_type.begin(), of_type.end());
  }
  for (int b = 0; b < spec.bikes && b < static_cast<int>(hosts.size()); ++b) {
    world.poles[hosts[b]].bike_chained = true;
    AddBike(world, world.poles[hosts[b]], b);
  }

  std::vector<int> meters;
  for (const Pole& p : world.poles) {
    if (p.type == PoleType::kParkingMeter) meters.push_back(p.id);
  }
  // A run of consecutive meters is bagged, as on the paper's street with ten covered meters.
  const int n = std::min<int>(spec.bagged_meters, meters.size());
  const int first = n > 0 ? static_cast<int>(random.UniformInt(0, meters.size() - n)) : 0;
  for (int k = 0; k < n; ++k) AddBag(world, world.poles[meters[first + k]]);
}

}  // namespace sws::worlds
