// The chair's particle-filter update (stack/localization/pole_particle_filter.h) against the
// number of particles (60 to 1,000) and the size of the map (200 to 100,000 landmarks): a city
// grid of sidewalks with a pole every 4 m on both sides, the chair on one of them seeing the
// poles within 8 m. One iteration = one Predict and one Update with ~8 observations. The landmark
// grid keeps the cost flat in the map size; it grows linearly in the particles.
//   build/bin/localization_benchmark [--benchmark_repetitions=3]
#include <benchmark/benchmark.h>

#include <cmath>

#include "stack/common/random.h"
#include "stack/localization/pole_particle_filter.h"

namespace {

using namespace sws;
using namespace sws::localization;

// About `count` poles on a square grid of blocks 60 m apart, both sides of each sidewalk.
std::vector<MapLandmark> City(int count) {
  std::vector<MapLandmark> out;
  const int per_street = 2 * 15;  // 60 m at 4 m, both sides (lehigh_loop: 193 poles on 944 m)
  const int streets = (count + per_street - 1) / per_street;
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(streets))));
  for (int s = 0; s < streets && static_cast<int>(out.size()) < count; ++s) {
    const double x0 = 60.0 * (s % side), y0 = 60.0 * (s / side);
    for (int k = 0; k < 15 && static_cast<int>(out.size()) < count; ++k)
      for (double dy : {-3.0, 3.0}) {
        MapLandmark l;
        l.id = static_cast<int>(out.size());
        l.mean = Eigen::Vector3d(x0 + 4.0 * k, y0 + dy, 0.05 + 0.07 * (l.id % 3));
        l.covariance = Eigen::Vector3d(0.0025, 0.0025, 1e-4).asDiagonal();
        out.push_back(l);
      }
  }
  return out;
}

void BM_ParticleFilterUpdate(benchmark::State& state) {
  const int particles = static_cast<int>(state.range(0)), landmarks = static_cast<int>(state.range(1));
  const std::vector<MapLandmark> city = City(landmarks);
  const LandmarkGrid grid(city);
  PoleParticleFilterConfig config;
  config.particles = particles;
  PoleParticleFilter filter(grid, config, RandomStream(7, "bench"));
  const Rigid2d truth(27.0, 0.0, 0.0);  // on the first street, mid-block
  filter.Initialize(truth, Eigen::Vector3d(0.01, 0.01, 1e-4).asDiagonal());
  std::vector<PoleMeasurement> seen;
  for (const MapLandmark& l : city) {
    const PredictedPole p = PredictPole(truth, l.mean);
    if (p.z(0) <= 8.0) seen.push_back(p.z);
  }
  for (auto _ : state) {
    filter.Predict(0.0, 0.0, 0.025);  // standing: the same scene every iteration
    benchmark::DoNotOptimize(filter.Update(seen, Rigid2d()));
  }
  state.counters["observations"] = static_cast<double>(seen.size());
  state.counters["landmarks"] = static_cast<double>(grid.size());
}
BENCHMARK(BM_ParticleFilterUpdate)
    ->ArgsProduct({{60, 250, 1000}, {200, 1000, 10000, 100000}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
