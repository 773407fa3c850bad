#include "stack/mapping/fence_rows.h"

#include <cmath>
#include <vector>

namespace sws::mapping {

LandmarkMap RemoveFenceRows(const LandmarkMap& map, const FenceRowConfig& config, int* removed) {
  *removed = 0;
  if (!config.enabled) return map;
  const size_t n = map.size();
  const auto thin = [&](size_t i) { return map[i].signature_m <= config.max_signature_m; };
  std::vector<bool> fence(n, false);
  const double min_cos = std::cos(config.min_row_angle_rad);
  for (size_t i = 0; i < n; ++i) {
    if (!thin(i)) continue;
    std::vector<size_t> near;
    for (size_t j = 0; j < n; ++j)
      if (j != i && thin(j) && (map[j].position_m - map[i].position_m).norm() <= config.max_spacing_m) near.push_back(j);
    for (size_t a = 0; a < near.size(); ++a) {
      for (size_t b = a + 1; b < near.size(); ++b) {
        const Eigen::Vector2d u = (map[near[a]].position_m - map[i].position_m).normalized();
        const Eigen::Vector2d v = (map[near[b]].position_m - map[i].position_m).normalized();
        if (u.dot(v) <= min_cos) fence[i] = fence[near[a]] = fence[near[b]] = true;
      }
    }
  }
  LandmarkMap out;
  for (size_t i = 0; i < n; ++i) {
    if (fence[i]) {
      ++*removed;
    } else {
      out.push_back(map[i]);
    }
  }
  return out;
}

}  // namespace sws::mapping
