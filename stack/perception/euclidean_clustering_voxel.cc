// Voxel-grid connected components: the same clusters as a k-d tree radius search, without PCL.
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "stack/perception/euclidean_clustering.h"

namespace sws::perception {

namespace {

struct UnionFind {
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);  // the smaller index is the root
  }
  std::vector<int> parent;
};

uint64_t CellKey(int64_t x, int64_t y, int64_t z) {
  constexpr int64_t kBias = 1 << 20;  // 21 bits per axis: +-1e6 cells
  return (static_cast<uint64_t>(x + kBias) << 42) | (static_cast<uint64_t>(y + kBias) << 21) |
         static_cast<uint64_t>(z + kBias);
}

}  // namespace

std::vector<Cluster> EuclideanClustersVoxel(const Points3& points, const ClusteringConfig& config) {
  if (points.empty()) return {};
  const double cell = config.tolerance_m;
  const float tol2 = static_cast<float>(config.tolerance_m * config.tolerance_m);
  // Points sorted by cell, each cell a contiguous run.
  std::vector<std::array<int64_t, 3>> cells(points.size());
  for (size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) cells[i][k] = static_cast<int64_t>(std::floor(points[i][k] / cell));
  std::unordered_map<uint64_t, std::vector<int>> grid;
  grid.reserve(points.size() / 4 + 1);
  for (size_t i = 0; i < points.size(); ++i)
    grid[CellKey(cells[i][0], cells[i][1], cells[i][2])].push_back(static_cast<int>(i));

  UnionFind sets(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3f& p = points[i];
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(CellKey(cells[i][0] + dx, cells[i][1] + dy, cells[i][2] + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= static_cast<int>(i)) continue;  // each pair once
            if ((points[j] - p).squaredNorm() <= tol2) sets.Join(static_cast<int>(i), j);
          }
        }
  }
  std::unordered_map<int, size_t> slot;
  std::vector<Cluster> clusters;
  for (size_t i = 0; i < points.size(); ++i) {
    const int root = sets.Find(static_cast<int>(i));
    auto [it, inserted] = slot.emplace(root, clusters.size());
    if (inserted) clusters.emplace_back();
    clusters[it->second].push_back(static_cast<int>(i));
  }
  std::erase_if(clusters, [&](const Cluster& c) {
    return static_cast<int>(c.size()) < config.min_points || static_cast<int>(c.size()) > config.max_points;
  });
  return clusters;  // roots are the smallest index and were met in ascending order
}

}  // namespace sws::perception
