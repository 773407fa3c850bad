// Pedestrians: standing ones (the paper's stationary false positives) and walking ones that move
// along the sidewalks at 0.8-1.6 m/s, each a MuJoCo mocap body whose pose the simulator sets from
// a PedestrianCrowd (the free walk Pedestrian::PositionAt(t), giving way to the robot).
#pragma once

#include "stack/common/random.h"
#include "worlds/world.h"

namespace sws::worlds {

void PlacePedestrians(World& world, RandomStream& random);

// A closed polygon offset to its left by `distance_m` (inward for a counter-clockwise convex one).
std::vector<Eigen::Vector2d> OffsetPolygon(const std::vector<Eigen::Vector2d>& polygon, double distance_m);

}  // namespace sws::worlds
