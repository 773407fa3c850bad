// Pole landmarks: placement rules per type along the curb sides (or a custom loop's path), size
// distributions from the spec, and the geoms that make each pole look like its kind.
//
// Placement rules: street signs stand near the ends of a side (intersections); hydrants, lamp
// posts, parking meters and trees stand in sequences along the curb at their spacing (meters on
// a fraction of sides only, at nearly regular spacing; trees in tree pits). Poles keep a gap of
// poles.min_gap_m between surfaces and stay clear of the corners where the loop turns.
#pragma once

#include "stack/common/random.h"
#include "worlds/world.h"

namespace sws::worlds {

void PlacePoles(World& world, RandomStream& random);

// Geoms of one pole (shaft first), appended to `geoms`.
void AppendPoleGeoms(const World& world, const Pole& pole, std::vector<SceneGeom>& geoms);

}  // namespace sws::worlds
