// The world changes since mapping: exactly the trees asked for are cut, planted and swapped, and
// nothing else in the world moves.
#include "worlds/world_changes.h"

#include <gtest/gtest.h>

#include <map>

#include "stack/common/error.h"
#include "worlds/world_generator.h"

namespace sws::worlds {
namespace {

WorldSpec LehighSpec() { return LoadWorldSpec(std::string(SWS_SOURCE_DIR) + "/worlds/lehigh_loop.yaml"); }

std::map<int, Pole> ById(const World& w) {
  std::map<int, Pole> out;
  for (const Pole& p : w.poles) out[p.id] = p;
  return out;
}

TEST(WorldChanges, CutsPlantsAndSwapsExactlyTheTreesAskedForAndMovesNothingElse) {
  const WorldSpec spec = LehighSpec();
  WorldSpec changed_spec = spec;
  changed_spec.changes = {.removed_trees = 10, .planted_trees = 10, .swapped_trees = 1, .swap_distance_m = 0.5};
  const World before = GenerateWorld(spec, spec.seed), after = GenerateWorld(changed_spec, spec.seed);
  const std::map<int, Pole> old_poles = ById(before), new_poles = ById(after);
  ASSERT_EQ(after.poles.size(), before.poles.size() + 10 - 10 - 1 + 1);

  int kept = 0;
  std::vector<Pole> gone, added;
  for (const auto& [id, p] : old_poles) {
    const auto it = new_poles.find(id);
    if (it == new_poles.end()) {
      gone.push_back(p);
      EXPECT_EQ(p.type, PoleType::kTree);
      EXPECT_FALSE(p.bike_chained);
      continue;
    }
    ++kept;
    EXPECT_EQ(it->second.position, p.position) << "pole " << id << " moved";
    EXPECT_EQ(it->second.radius_m, p.radius_m);
  }
  for (const auto& [id, p] : new_poles)
    if (!old_poles.count(id)) added.push_back(p);
  EXPECT_EQ(gone.size(), 11u);
  ASSERT_EQ(added.size(), 11u);
  EXPECT_EQ(kept, static_cast<int>(before.poles.size()) - 11);

  // One new tree stands 0.5 m from a cut one, with its radius; the ten others 2 m clear of all.
  int swaps = 0;
  for (const Pole& a : added) {
    EXPECT_EQ(a.type, PoleType::kTree);
    bool is_swap = false;
    for (const Pole& g : gone)
      is_swap |= std::abs((a.position - g.position).norm() - 0.5) < 1e-9 && a.radius_m == g.radius_m;
    swaps += is_swap;
    if (is_swap) continue;
    for (const Pole& q : after.poles)
      if (q.id != a.id) EXPECT_GE((q.position - a.position).norm(), q.radius_m + a.radius_m + 2.0 - 1e-9);
  }
  EXPECT_EQ(swaps, 1);

  // The geoms of the cut trees are gone, the new ones' are there; pedestrians are untouched.
  const auto has_geom = [](const World& w, int id) {
    const std::string prefix = "pole_" + std::string(4 - std::to_string(id).size(), '0') + std::to_string(id) + "_";
    for (const SceneGeom& g : w.geoms)
      if (g.name.starts_with(prefix)) return true;
    return false;
  };
  for (const Pole& g : gone) EXPECT_FALSE(has_geom(after, g.id)) << g.id;
  for (const Pole& a : added) EXPECT_TRUE(has_geom(after, a.id)) << a.id;
  ASSERT_EQ(after.pedestrians.size(), before.pedestrians.size());
  for (size_t i = 0; i < after.pedestrians.size(); ++i) EXPECT_EQ(after.pedestrians[i].path, before.pedestrians[i].path);
}

TEST(WorldChanges, AskingForMoreTreesThanTheWorldHasIsAnError) {
  WorldSpec spec = LehighSpec();
  spec.changes.removed_trees = 10000;
  try {
    GenerateWorld(spec, spec.seed);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("removed_trees + swapped_trees: 10000"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sws::worlds
