// Pictures of a generated world, so a person can see it: a top-down map (sidewalks, buildings,
// poles coloured by type, the route network with stops and closures, labelled destinations)
// and a street-level perspective view from the loop.
#pragma once

#include <string>

#include "sim/plot/image.h"
#include "worlds/world.h"

namespace sws::sim {

struct WorldViewOptions {
  std::string view = "top";  // "top" or "street"
  int width = 1600;
  int height = 1200;
  double street_loop_fraction = 0.03;
  std::string frame = "loop";  // top view extent: "loop" (the loop and its neighbours) or "world"  // where on the loop the street view stands, in [0, 1)
};

// Renders the world off-screen (OSMesa). Throws InputError for bad options.
Image RenderWorldView(const worlds::World& world, const WorldViewOptions& options);

}  // namespace sws::sim
