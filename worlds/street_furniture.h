// Street furniture and changes to poles: benches on the sidewalks, bikes chained to poles (the
// paper's missed lamp post) and bags over parking meters (changed signatures).
#pragma once

#include "stack/common/random.h"
#include "worlds/world.h"

namespace sws::worlds {

void PlaceStreetFurniture(World& world, RandomStream& random);

}  // namespace sws::worlds
