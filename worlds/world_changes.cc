#include "worlds/world_changes.h"

#include <fmt/format.h>

#include <algorithm>

#include "stack/common/error.h"
#include "worlds/poles.h"
#include "worlds/world.h"

namespace sws::worlds {
namespace {

// The trees that may be cut down: on a curb side, no bike chained to them.
std::vector<size_t> RemovableTrees(const World& world) {
  std::vector<size_t> out;
  for (size_t i = 0; i < world.poles.size(); ++i) {
    const Pole& p = world.poles[i];
    if (p.type == PoleType::kTree && p.curb_side >= 0 && !p.bike_chained) out.push_back(i);
  }
  return out;
}

// Whether a tree of radius_m fits at xy: gap_m clear of every pole but except_id, clear of
// standing people, benches and bikes.
bool RoomForTree(const World& world, const Eigen::Vector2d& xy, double radius_m, double gap_m, int except_id) {
  for (const Pole& q : world.poles)
    if (q.id != except_id && (q.position - xy).norm() < q.radius_m + radius_m + gap_m) return false;
  for (const Pedestrian& p : world.pedestrians)
    if (!p.walking && (p.path.front() - xy).norm() < p.radius_m + radius_m + 0.5) return false;
  for (const Distractor& d : world.distractors)
    if ((d.type == DistractorType::kBench || d.type == DistractorType::kBike) && (d.position - xy).norm() < radius_m + 1.5)
      return false;
  return true;
}

void RemovePole(World& world, int id) {
  const std::string prefix = fmt::format("pole_{:04d}_", id);
  std::erase_if(world.geoms, [&](const SceneGeom& g) { return g.name.starts_with(prefix); });
  std::erase_if(world.poles, [&](const Pole& p) { return p.id == id; });
}

void AddPole(World& world, Pole pole) {
  int next = 0;
  for (const Pole& p : world.poles) next = std::max(next, p.id + 1);
  pole.id = next;
  pole.base_elevation_m = world.SurfaceElevation(pole.position);
  world.poles.push_back(pole);
  AppendPoleGeoms(world, world.poles.back(), world.geoms);
}

// A fresh tree at arc length s on a curb side, sized by the world's tree spec.
Pole NewTree(const World& world, int side, double s, RandomStream& random) {
  const PoleTypeSpec& t = world.spec.poles.tree;
  const CurbSide& c = world.curb_sides[static_cast<size_t>(side)];
  Pole p;
  p.type = PoleType::kTree;
  p.radius_m = random.Uniform(t.radius_min_m, t.radius_max_m);
  p.height_m = random.Uniform(t.height_min_m, t.height_max_m);
  p.position = c.start + c.Direction() * s + c.inward * t.inset_m;
  p.surface = "bark";
  p.curb_side = side;
  p.crown_radius_m = random.Uniform(1.8, 3.2);
  p.crown_half_height_m = random.Uniform(1.5, 2.5);
  return p;
}

}  // namespace

void ApplyWorldChanges(World& world, RandomStream& random) {
  const WorldChangesSpec& changes = world.spec.changes;
  if (!changes.Any()) return;
  std::vector<size_t> trees = RemovableTrees(world);
  const size_t cut = static_cast<size_t>(changes.removed_trees + changes.swapped_trees);
  if (cut > trees.size())
    throw InputError(fmt::format("removed_trees + swapped_trees: {} trees to cut down, but the world has only {} that may be (on a curb, no bike chained)",
                                 cut, trees.size()));
  for (size_t i = trees.size(); i > 1; --i) std::swap(trees[i - 1], trees[random.UniformInt(0, i - 1)]);
  std::vector<int> removed, swapped;
  for (size_t k = 0; k < cut; ++k) (k < static_cast<size_t>(changes.removed_trees) ? removed : swapped).push_back(world.poles[trees[k]].id);

  // Swaps first, while the old tree still stands in the list: its replacement keeps its radius.
  for (int id : swapped) {
    const auto old = std::find_if(world.poles.begin(), world.poles.end(), [&](const Pole& p) { return p.id == id; });
    const Pole tree = *old;
    const CurbSide& c = world.curb_sides[static_cast<size_t>(tree.curb_side)];
    const double first = random.Uniform() < 0.5 ? 1.0 : -1.0;
    bool planted = false;
    for (double dir : {first, -first}) {
      const Eigen::Vector2d xy = tree.position + c.Direction() * (dir * changes.swap_distance_m);
      if (!RoomForTree(world, xy, tree.radius_m, world.spec.poles.min_gap_m, id)) continue;
      RemovePole(world, id);
      Pole moved = tree;
      moved.position = xy;
      AddPole(world, moved);
      planted = true;
      break;
    }
    if (!planted) RemovePole(world, id);  // no room either way: the tree is only cut down
  }
  for (int id : removed) RemovePole(world, id);

  std::vector<int> sides;
  for (size_t i = 0; i < world.curb_sides.size(); ++i)
    if (world.curb_sides[i].on_loop) sides.push_back(static_cast<int>(i));
  int planted = 0;
  for (int attempt = 0; planted < changes.planted_trees && !sides.empty() && attempt < 200 * changes.planted_trees; ++attempt) {
    const int side = sides[random.UniformInt(0, sides.size() - 1)];
    const double clear = world.spec.grid.sidewalk_width_m + 1.0, length = world.curb_sides[static_cast<size_t>(side)].Length();
    if (length < 2 * clear + 1) continue;
    const Pole tree = NewTree(world, side, random.Uniform(clear, length - clear), random);
    if (!RoomForTree(world, tree.position, tree.radius_m, 2.0, -1)) continue;
    AddPole(world, tree);
    ++planted;
  }
  if (planted < changes.planted_trees)
    throw InputError(fmt::format("planted_trees: room for only {} of {} new trees at least 2 m from any pole",
                                 planted, changes.planted_trees));
}

}  // namespace sws::worlds
