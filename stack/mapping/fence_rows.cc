#include "stack/mapping/fence_rows.h"

#include <cmath>
#include <vector>

namespace sws::mapping {

LandmarkMap RemoveFenceRows(const LandmarkMap& map, const FenceRowConfig& config, int* removed) {
  *removed = 0;
  if (!config.enabled) return map;
  const size_t n = map.size();
  const double min_cos = std::cos(config.min_row_angle_rad);
  const auto distance = [&](size_t i, size_t j) { return (map[j].position_m - map[i].position_m).norm(); };
  // The angle at m between a and b is at least min_row_angle_rad: the three are nearly in line.
  const auto in_line = [&](size_t a, size_t m, size_t b) {
    const Eigen::Vector2d u = (map[a].position_m - map[m].position_m).normalized();
    const Eigen::Vector2d v = (map[b].position_m - map[m].position_m).normalized();
    return u.dot(v) <= min_cos;
  };
  // Pairs (j, k) of landmarks in `among` within max_spacing_m of i on either side of it, in line.
  const auto flanking = [&](size_t i, const std::vector<bool>& among, const auto& visit) {
    std::vector<size_t> near;
    for (size_t j = 0; j < n; ++j)
      if (j != i && among[j] && distance(i, j) <= config.max_spacing_m) near.push_back(j);
    for (size_t a = 0; a < near.size(); ++a)
      for (size_t b = a + 1; b < near.size(); ++b)
        if (in_line(near[a], i, near[b])) visit(near[a], near[b]);
  };
  std::vector<bool> thin(n);
  for (size_t i = 0; i < n; ++i) thin[i] = map[i].signature_m <= config.max_signature_m;
  std::vector<bool> row_thin = thin;  // with the thicker posts between two thin ones
  for (size_t i = 0; i < n; ++i) {
    if (thin[i] || map[i].signature_m > config.max_member_signature_m) continue;
    flanking(i, thin, [&](size_t j, size_t k) {
      if (std::abs(distance(j, i) - distance(i, k)) <= config.max_spacing_change_m) row_thin[i] = true;
    });
  }
  std::vector<bool> fence(n, false);
  for (size_t i = 0; i < n; ++i) {
    if (row_thin[i]) flanking(i, row_thin, [&](size_t j, size_t k) { fence[i] = fence[j] = fence[k] = true; });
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
