// What changed in a world since its map was made (paper section 7): trees cut down, trees
// planted, and the pathological case of a tree cut down and one of the same radius planted close
// by, which a map-based localizer may take for the old one. Applied to a generated world after
// everything else, from its own random stream, so that the rest of the world stays as it was.
#pragma once

#include "stack/common/random.h"

namespace sws::worlds {

struct World;

struct WorldChangesSpec {
  int removed_trees = 0;         // trees cut down (never one a bike is chained to)
  int planted_trees = 0;         // new trees in the curb strip, at least 2 m from any pole
  int swapped_trees = 0;         // a tree cut down and one of its radius planted swap_distance_m along the curb
  double swap_distance_m = 1.0;

  template <class A>
  void Visit(A& a) {
    a("removed_trees", removed_trees, {0, 100000});
    a("planted_trees", planted_trees, {0, 100000});
    a("swapped_trees", swapped_trees, {0, 100000});
    a("swap_distance_m", swap_distance_m, {0.2, 10.0});
  }
  bool Any() const { return removed_trees > 0 || planted_trees > 0 || swapped_trees > 0; }
};

// Edits world.poles and the pole geoms as world.spec.changes says. New poles get ids after the
// largest. Throws InputError when the world has too few trees, or no room, for what is asked.
void ApplyWorldChanges(World& world, RandomStream& random);

}  // namespace sws::worlds
