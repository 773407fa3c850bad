#include "stack/perception/euclidean_clustering.h"

#include <gtest/gtest.h>

#include "stack/common/random.h"

namespace sws::perception {
namespace {

TEST(EuclideanClustering, JoinsWithinToleranceAndSplitsBeyond) {
  const Points3 points = {{0, 0, 0}, {0.09f, 0, 0}, {0.18f, 0, 0}, {0.30f, 0, 0}, {0.39f, 0, 0}};
  ClusteringConfig config;
  config.tolerance_m = 0.10;
  config.min_points = 1;
  for (auto* f : {&EuclideanClustersPcl, &EuclideanClustersVoxel}) {
    const std::vector<Cluster> clusters = f(points, config);
    ASSERT_EQ(clusters.size(), 2u);
    EXPECT_EQ(clusters[0], (Cluster{0, 1, 2}));  // chained through the middle point
    EXPECT_EQ(clusters[1], (Cluster{3, 4}));
  }
}

TEST(EuclideanClustering, VoxelGridGivesPclsClustersOnRandomScenes) {
  RandomStream random(7, "clusters");
  for (int scene = 0; scene < 20; ++scene) {
    Points3 points;
    // Poles, blobs and scattered points, some close enough to chain, some not.
    const int blobs = random.UniformInt(3, 12);
    for (int b = 0; b < blobs; ++b) {
      const Eigen::Vector3f c(random.Uniform(-5, 5), random.Uniform(-5, 5), random.Uniform(0, 2));
      const double spread = random.Uniform(0.02, 0.3);
      const int n = random.UniformInt(5, 400);
      for (int i = 0; i < n; ++i)
        points.push_back(c + Eigen::Vector3f(random.Normal(0, spread), random.Normal(0, spread), random.Normal(0, 3 * spread)));
    }
    for (int i = 0; i < 300; ++i) points.emplace_back(random.Uniform(-6, 6), random.Uniform(-6, 6), random.Uniform(-1, 3));
    ClusteringConfig config;
    config.tolerance_m = random.Uniform(0.05, 0.3);
    config.min_points = random.UniformInt(1, 20);
    EXPECT_EQ(EuclideanClustersVoxel(points, config), EuclideanClustersPcl(points, config)) << "scene " << scene;
  }
}

TEST(EuclideanClustering, HonoursSizeLimitsAndEmptyInput) {
  ClusteringConfig config;
  config.min_points = 3;
  config.max_points = 4;
  const Points3 points = {{0, 0, 0}, {0.05f, 0, 0}, {5, 0, 0}, {5.05f, 0, 0}, {5.1f, 0, 0}};
  EXPECT_EQ(EuclideanClustersVoxel(points, config), (std::vector<Cluster>{{2, 3, 4}}));
  EXPECT_EQ(EuclideanClustersPcl(points, config), (std::vector<Cluster>{{2, 3, 4}}));
  EXPECT_TRUE(EuclideanClustersVoxel({}, config).empty());
  EXPECT_TRUE(EuclideanClustersPcl({}, config).empty());
}

}  // namespace
}  // namespace sws::perception
