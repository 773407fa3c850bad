// The ground under everything: street and block slabs that follow the terrain exactly (one
// sloped box per planar piece), curb ramps, crosswalk paint and custom loop paths.
#pragma once

#include "worlds/world.h"

namespace sws::worlds {

// Appends the ground geoms to world.geoms. Needs LayOutStreets first.
void BuildGround(World& world);

}  // namespace sws::worlds
