// The landmarks a dropout run keeps (paper 6.2: landmarks removed from the map at random).
#pragma once

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace sws::scenarios {

// Indices into `landmarks` of the round(fraction * N) it keeps, in the order of their keys.
// Each landmark draws a key from `seed` and the name of what it stands for: the nearest of
// `true_poles` within `match_m` (m) when the world is known, otherwise its own position to
// 0.1 m. So a map built again, with a pole added or positions moved by centimetres, keeps the
// same subset but for a landmark or two, and a lower fraction's subset lies inside a higher one's.
// `fraction` is in [0, 1].
std::vector<size_t> LandmarkSubset(const std::vector<Eigen::Vector2d>& landmarks,
                                   const std::vector<Eigen::Vector2d>& true_poles, double fraction, uint64_t seed,
                                   double match_m = 0.5);

}  // namespace sws::scenarios
