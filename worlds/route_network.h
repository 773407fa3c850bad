// The ground-truth route network (paper section 4.4): a directed graph of sidewalk waypoints,
// each edge with length, speed limit, stop condition (street crossings) and weight = expected
// travel time; destinations snap to nodes; closures mark edges closed.
#pragma once

#include <optional>
#include <vector>

#include "worlds/world.h"

namespace sws::worlds {

// Builds world.route from the loop (coverage "loop") or every block's sidewalk ring and
// crosswalk (coverage "all"), then adds destinations and closures.
void BuildRouteNetwork(World& world);

// Shortest path by weight over open edges (Dijkstra); node ids from start to goal, or nullopt
// when the goal cannot be reached.
std::optional<std::vector<int>> ShortestPath(const RouteNetwork& route, int start, int goal);

}  // namespace sws::worlds
