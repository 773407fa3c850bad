// MJCF emission: a World as one self-contained MuJoCo 2.2.2 model. Static scenery sits in the
// world body (only the ground in contact detection), pedestrians are mocap bodies, and geom
// groups follow scene_geom.h so sensors and renders can filter.
#pragma once

#include <string>

#include "worlds/world.h"

namespace sws::worlds {

// Elements another part (the simulator's robot) adds to the world's model.
struct MjcfAdditions {
  std::string worldbody;  // bodies appended inside <worldbody>
  std::string sections;   // top-level sections appended before </mujoco> (<actuator>, <contact>, ...)
  double timestep_s = 0.002;
};

std::string WorldToMjcf(const World& world, const MjcfAdditions& additions = {});

}  // namespace sws::worlds
