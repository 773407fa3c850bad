// Euclidean clustering (paper section 4.2.2): the connected components of the graph that joins
// points closer than `tolerance_m`, keeping components with [min_points, max_points] points.
// Two implementations that give the same clusters: PCL's EuclideanClusterExtraction on a k-d
// tree, and a voxel grid of cell size tolerance_m whose 27-cell neighbourhoods are searched with
// the exact distance test and joined by union-find (bench/segmentation_benchmark compares them).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sws::perception {

using Points3 = std::vector<Eigen::Vector3f>;
using Cluster = std::vector<int>;  // indices into the point set, ascending

struct ClusteringConfig {
  double tolerance_m = 0.10;
  int min_points = 10;
  int max_points = 1'000'000;

  template <class A>
  void Visit(A& a) {
    a("tolerance_m", tolerance_m, {0.001, 10.0});
    a("min_points", min_points, {1, 1'000'000'000});
    a("max_points", max_points, {1, 1'000'000'000});
  }
};

// Clusters sorted by their smallest index, so both implementations list them alike.
std::vector<Cluster> EuclideanClustersPcl(const Points3& points, const ClusteringConfig& config);
std::vector<Cluster> EuclideanClustersVoxel(const Points3& points, const ClusteringConfig& config);

}  // namespace sws::perception
