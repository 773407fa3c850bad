// Euclidean clustering at 10 cm (paper section 4.2.2) on a side-lidar-like window: PCL's
// EuclideanClusterExtraction (k-d tree) against the voxel-grid union-find that gives the same
// clusters (checked here and in stack/perception/euclidean_clustering_test.cc). The pipeline uses
// the faster one (LandmarkSegmentationConfig::voxel_clustering).
//   build/bin/clustering_benchmark --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "stack/common/random.h"
#include "stack/perception/euclidean_clustering.h"

namespace {

using sws::perception::Points3;

// A window of 150 vertical scans 1.2 cm apart: a facade 3.5 m away, four poles and a person on
// the sidewalk, 1 cm noise; about as many points as the trike's windows after ground removal.
Points3 Window() {
  sws::RandomStream random(5, "window");
  Points3 points;
  for (int s = 0; s < 150; ++s) {
    const double x = 0.012 * s;
    for (double z = 0.06; z < 1.9; z += 0.018) points.emplace_back(x, 3.5 + random.Normal(0, 0.01), z);  // facade
    for (const double px : {0.3, 0.8, 1.2, 1.6}) {
      if (std::abs(x - px) < 0.06) {
        for (double z = 0.06; z < 1.9; z += 0.018)
          points.emplace_back(x, 1.0 - std::sqrt(std::max(0.0, 0.0036 - (x - px) * (x - px))) + random.Normal(0, 0.01), z);
      }
    }
  }
  return points;
}

void BM_ClusterPcl(benchmark::State& state) {
  const Points3 points = Window();
  sws::perception::ClusteringConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(sws::perception::EuclideanClustersPcl(points, config));
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_ClusterPcl)->Unit(benchmark::kMillisecond);

void BM_ClusterVoxel(benchmark::State& state) {
  const Points3 points = Window();
  sws::perception::ClusteringConfig config;
  for (auto _ : state) benchmark::DoNotOptimize(sws::perception::EuclideanClustersVoxel(points, config));
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_ClusterVoxel)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  const Points3 points = Window();
  const sws::perception::ClusteringConfig config;
  if (sws::perception::EuclideanClustersPcl(points, config) != sws::perception::EuclideanClustersVoxel(points, config)) {
    std::fprintf(stderr, "clustering_benchmark: the two clusterings differ on the benchmark window\n");
    return EXIT_FAILURE;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return EXIT_SUCCESS;
}
