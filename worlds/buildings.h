// Buildings along the property lines, with the facade details that fooled the paper's pole
// segmentation: exposed facade corners, window and door supports (mullions) on glass fronts,
// and chain-link fence posts.
#pragma once

#include "stack/common/random.h"
#include "worlds/world.h"

namespace sws::worlds {

// Appends buildings, fences and their distractors to the world. Park blocks stay open.
void BuildBuildings(World& world, RandomStream& random);

}  // namespace sws::worlds
