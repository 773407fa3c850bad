// GenerateWorld: a WorldSpec and a seed to a World, deterministically (same spec and seed, same
// world, bit for bit).
#pragma once

#include <cstdint>

#include "worlds/world.h"

namespace sws::worlds {

World GenerateWorld(const WorldSpec& spec, uint64_t seed);

}  // namespace sws::worlds
