// False landmarks for a scenario's map (paper section 6.2: the false positives left in the map,
// localization's failing case). They are put where a mapping pipeline puts its false positives:
// at the world's pole-like distractors (facade corners, window and door supports, fence posts),
// at least 0.5 m from any landmark the map has, with a thin pole's signature.
#pragma once

#include <cstdint>

#include "stack/mapping/landmark.h"
#include "worlds/world.h"

namespace sws::scenarios {

// The map with round(fraction * map.size()) false landmarks added (fewer when the world has
// fewer free distractors), chosen by `seed`. Their ids follow the map's largest.
mapping::LandmarkMap WithFalseLandmarks(const mapping::LandmarkMap& map, const worlds::World& world, double fraction,
                                        uint64_t seed);

}  // namespace sws::scenarios
