#include "worlds/buildings.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sws::worlds {
namespace {

constexpr double kGroundFloorHeight = 3.2;  // height of glass fronts and their supports (m)
constexpr double kGlassRecess = 0.5;        // glass front set back behind its supports (m)

// A frame along a curb side's property line: s along the side, d inward from the property line.
struct SideFrame {
  Eigen::Vector2d origin, dir, inward;
  double length;
  Eigen::Vector2d At(double s, double d) const { return origin + dir * s + inward * d; }
  AlignedBox2d Box(double s0, double s1, double d0, double d1) const {
    AlignedBox2d b(At(s0, d0));
    b.extend(At(s1, d1));
    return b;
  }
};

SideFrame PropertyLine(const CurbSide& side, double sidewalk) {
  const Eigen::Vector2d dir = side.Direction();
  return {side.start + side.inward * sidewalk + dir * sidewalk, dir, side.inward, side.Length() - 2 * sidewalk};
}

double LotDepth(const Block& block, const CurbSide& side) {
  const Eigen::Vector2d size = block.lot_box.sizes();
  return std::abs(side.inward.x()) > 0.5 ? size.x() : size.y();
}

bool Overlaps(const std::vector<Building>& buildings, const AlignedBox2d& box) {
  for (const Building& b : buildings) {
    if (b.footprint.intersects(box)) return true;
  }
  return false;
}

// Lowest and highest surface elevation over a footprint's corners.
std::pair<double, double> ElevationRange(const World& world, const AlignedBox2d& box) {
  double lo = 1e9, hi = -1e9;
  for (auto c : {AlignedBox2d::BottomLeft, AlignedBox2d::BottomRight, AlignedBox2d::TopLeft, AlignedBox2d::TopRight}) {
    const double z = world.SurfaceElevation(box.corner(c));
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  return {lo, hi};
}

class BuildingPlacer {
 public:
  BuildingPlacer(World& world, RandomStream& random) : world_(world), random_(random), spec_(world.spec.scene) {}

  void PlaceSide(int side_index) {
    const CurbSide& side = world_.curb_sides[side_index];
    const Block& block = world_.blocks[side.block];
    const SideFrame frame = PropertyLine(side, world_.spec.grid.sidewalk_width_m);
    const double max_depth = std::max(4.0, LotDepth(block, side) / 2 - 0.5);
    double s = 0.0;
    while (s < frame.length - spec_.building_width_min_m) {
      if (random_.Bernoulli(spec_.fence_fraction)) {
        const double len = std::min(random_.Uniform(10.0, 25.0), frame.length - s);
        Fence(frame, s, s + len);
        s += len;
      } else {
        const double width = std::min(random_.Uniform(spec_.building_width_min_m, spec_.building_width_max_m), frame.length - s);
        const double setback = random_.Uniform(0.0, spec_.setback_max_m);
        const double depth = random_.Uniform(std::min(10.0, max_depth), std::min(25.0, max_depth));
        const bool glass = random_.Bernoulli(spec_.glass_front_fraction);
        Place(frame, side_index, s, s + width, setback, depth, glass);
        s += width;
      }
      if (random_.Bernoulli(spec_.building_gap_probability)) s += random_.Uniform(2.0, 8.0);
    }
  }

  // Front corners not hidden by a neighbouring building are facade-corner distractors.
  void CountFacadeCorners() {
    for (const Building& b : world_.buildings) {
      const CurbSide& side = world_.curb_sides[b.front_side];
      const Eigen::Vector2d dir = side.Direction();
      const Eigen::Vector2d c = b.footprint.center();
      const Eigen::Vector2d half = b.footprint.sizes() / 2;
      const double along = dir.cwiseAbs().dot(half);
      const double front = side.inward.cwiseAbs().dot(half);
      for (double sign : {-1.0, 1.0}) {
        const Eigen::Vector2d corner = c + dir * (sign * along) - side.inward * front;
        const Eigen::Vector2d probe = corner + dir * (sign * 0.3) + side.inward * 0.3;
        bool hidden = false;
        for (const Building& o : world_.buildings) hidden = hidden || (&o != &b && o.footprint.contains(probe));
        if (!hidden) world_.distractors.push_back({DistractorType::kFacadeCorner, corner, -1});
      }
    }
  }

 private:
  void Place(const SideFrame& f, int side_index, double s0, double s1, double setback, double depth, bool glass) {
    const double front = setback + (glass ? kGlassRecess : 0.0);
    const AlignedBox2d box = f.Box(s0, s1, front, front + depth);
    if (Overlaps(world_.buildings, AlignedBox2d(box.min().array() - 0.3, box.max().array() + 0.3))) return;
    const auto [zlo, zhi] = ElevationRange(world_, box);
    Building b;
    b.footprint = box;
    b.base_z = zlo - 0.3;
    b.top_z = zhi + random_.Uniform(spec_.building_height_min_m, spec_.building_height_max_m);
    b.front_side = side_index;
    b.glass_front = glass;
    const int id = static_cast<int>(world_.buildings.size());
    world_.buildings.push_back(b);
    static const char* kFacades[] = {"brick", "stone", "stucco"};
    const Eigen::Vector2d c = box.center();
    const Eigen::Vector2d half = box.sizes() / 2;
    world_.geoms.push_back(UprightBox(fmt::format("building_{:04d}", id), {c.x(), c.y(), (b.base_z + b.top_z) / 2},
                                      {half.x(), half.y(), (b.top_z - b.base_z) / 2}, 0.0, kGroupStructure,
                                      kFacades[random_.UniformInt(0, 2)]));
    if (glass) GlassFront(f, id, s0, s1, setback);
  }

  // Mullions at the front line, a door with its two supports in the middle, glass behind.
  void GlassFront(const SideFrame& f, int building, double s0, double s1, double setback) {
    const double door = (s0 + s1) / 2;
    const double yaw = std::atan2(f.dir.y(), f.dir.x());
    auto support = [&](double s, DistractorType type, double height) {
      const Eigen::Vector2d p = f.At(s, setback + 0.08);
      const double z = world_.SurfaceElevation(p);
      world_.geoms.push_back(UprightBox(fmt::format("b{:04d}_{}_{:02d}", building, DistractorTypeName(type), support_count_++),
                                        {p.x(), p.y(), z + height / 2}, {0.04, 0.06, height / 2}, yaw, kGroupStructure,
                                        "mullion"));
      world_.distractors.push_back({type, p, -1});
    };
    support(door - 0.6, DistractorType::kDoorSupport, 2.4);
    support(door + 0.6, DistractorType::kDoorSupport, 2.4);
    for (double s = s0 + 0.3; s <= s1 - 0.3; s += spec_.mullion_spacing_m) {
      if (std::abs(s - door) > 1.0) support(s, DistractorType::kWindowSupport, kGroundFloorHeight);
    }
    const Eigen::Vector2d mid = f.At((s0 + s1) / 2, setback + kGlassRecess - 0.05);
    const double z = world_.SurfaceElevation(mid);
    world_.geoms.push_back(UprightBox(fmt::format("b{:04d}_glass", building), {mid.x(), mid.y(), z + kGroundFloorHeight / 2},
                                      {(s1 - s0) / 2, 0.01, kGroundFloorHeight / 2}, yaw, kGroupMarking, "glass"));
  }

  // Chain-link fence: posts the lidar sees, mesh it mostly does not (a marking).
  void Fence(const SideFrame& f, double s0, double s1) {
    const int id = fence_count_++;
    const double yaw = std::atan2(f.dir.y(), f.dir.x());
    int k = 0;
    for (double s = s0 + 0.2; s <= s1 - 0.2; s += spec_.fence_post_spacing_m) {
      const Eigen::Vector2d p = f.At(s, 0.05);
      const double z = world_.SurfaceElevation(p);
      world_.geoms.push_back(UprightCylinder(fmt::format("fence{:03d}_post{:02d}", id, k++), {p.x(), p.y(), z},
                                             random_.Uniform(0.025, 0.035), 1.8, kGroupStructure, "fence_post"));
      world_.distractors.push_back({DistractorType::kFencePost, p, -1});
    }
    const Eigen::Vector2d mid = f.At((s0 + s1) / 2, 0.05);
    world_.geoms.push_back(UprightBox(fmt::format("fence{:03d}_mesh", id),
                                      {mid.x(), mid.y(), world_.SurfaceElevation(mid) + 0.9},
                                      {(s1 - s0) / 2 - 0.2, 0.005, 0.9}, yaw, kGroupMarking, "fence_mesh"));
  }

  World& world_;
  RandomStream& random_;
  const SceneSpec& spec_;
  int support_count_ = 0;
  int fence_count_ = 0;
};

}  // namespace

void BuildBuildings(World& world, RandomStream& random) {
  BuildingPlacer placer(world, random);
  for (size_t i = 0; i < world.curb_sides.size(); ++i) {
    if (!world.blocks[world.curb_sides[i].block].park) placer.PlaceSide(static_cast<int>(i));
  }
  placer.CountFacadeCorners();
}

}  // namespace sws::worlds
