// MJCF emission: a World as one self-contained MuJoCo 2.2.2 model. Static scenery sits in the
// world body (only the ground in contact detection), pedestrians are mocap bodies, and geom
// groups follow scene_geom.h so sensors and renders can filter.
#pragma once

#include <string>

#include "worlds/world.h"

namespace sws::worlds {

std::string WorldToMjcf(const World& world);

}  // namespace sws::worlds
