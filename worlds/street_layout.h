// The layout of a world before anything stands in it: blocks, curb sides, terrain, the sidewalk
// loop, and the crossings and curb ramps the loop and the route network use.
#pragma once

#include "worlds/world.h"

namespace sws::worlds {

// Fills world.blocks, curb_sides, terrain, bounds, loop, loop_length_m, crossings and ramps from
// world.spec. The map origin is the centre of the loop's blocks.
void LayOutStreets(World& world);

// Crossings of the route network's "all" coverage: one crosswalk at each side of every
// intersection between two blocks, at the loop's offset from the curb.
std::vector<Crossing> GridCrosswalks(const World& world);

// A ramp at each end of a crossing.
void AddRampsFor(const Crossing& crossing, std::vector<Ramp>& ramps);

}  // namespace sws::worlds
