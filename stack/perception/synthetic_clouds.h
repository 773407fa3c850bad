// Synthetic point clouds for tests: what a side-looking scanner sees of simple shapes.
#pragma once

#include <algorithm>
#include <cmath>

#include "stack/common/random.h"
#include "stack/perception/euclidean_clustering.h"

namespace sws::perception {

// What a side-looking scanner at the origin, driving along x, sees of an upright cylinder at
// (x0, y0), y0 > 0: vertical scan planes x = const `spacing` apart, each hitting the near surface
// every 3 cm from z0 to z1, with 1 cm range noise.
inline void AddHalfSeenCylinder(Points3& points, RandomStream& random, double x0, double y0, double radius, double z0,
                                double z1, double spacing = 0.015) {
  for (double x = x0 - radius; x <= x0 + radius; x += spacing) {
    const double y = y0 - std::sqrt(std::max(0.0, radius * radius - (x - x0) * (x - x0)));
    for (double z = z0; z <= z1; z += 0.03) points.emplace_back(x, y + random.Normal(0, 0.01), z);
  }
}

// Every index of `points`: the whole cloud as one cluster.
inline Cluster All(const Points3& points) {
  Cluster c(points.size());
  for (size_t i = 0; i < c.size(); ++i) c[i] = static_cast<int>(i);
  return c;
}

}  // namespace sws::perception
