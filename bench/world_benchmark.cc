// World generation and MuJoCo cost per shipped world: generation time, MJCF compile time, and
// physics steps per second of the world alone (pedestrians moving, no robot yet).
// Run: build/bin/world_benchmark [--benchmark_filter=city]
#include <benchmark/benchmark.h>

#include "sim/model/model_loader.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_files.h"
#include "worlds/world_generator.h"

namespace sws {
namespace {

worlds::WorldSpec Spec(const std::string& name) {
  return worlds::LoadWorldSpec(std::string(SWS_SOURCE_DIR) + "/worlds/" + name + ".yaml");
}

void BM_GenerateWorld(benchmark::State& state, const std::string& name) {
  const worlds::WorldSpec spec = Spec(name);
  int geoms = 0;
  for (auto _ : state) {
    worlds::World w = worlds::GenerateWorld(spec, spec.seed);
    geoms = worlds::GeomCount(w);
    benchmark::DoNotOptimize(w);
  }
  state.counters["geoms"] = geoms;
}

void BM_GenerateAndWriteMjcf(benchmark::State& state, const std::string& name) {
  const worlds::WorldSpec spec = Spec(name);
  size_t bytes = 0;
  for (auto _ : state) {
    const std::string xml = worlds::WorldToMjcf(worlds::GenerateWorld(spec, spec.seed));
    bytes = xml.size();
    benchmark::DoNotOptimize(xml);
  }
  state.counters["mjcf_bytes"] = static_cast<double>(bytes);
}

void BM_LoadModel(benchmark::State& state, const std::string& name) {
  const worlds::WorldSpec spec = Spec(name);
  const std::string xml = worlds::WorldToMjcf(worlds::GenerateWorld(spec, spec.seed));
  int ngeom = 0;
  for (auto _ : state) {
    sim::LoadedModel m = sim::LoadModelFromString(xml, name + ".xml");
    ngeom = m.model->ngeom;
    benchmark::DoNotOptimize(m);
  }
  state.counters["ngeom"] = ngeom;
}

// mj_step on the world model; pedestrians' mocap poses updated every step as the sim will.
void BM_StepWorld(benchmark::State& state, const std::string& name) {
  const worlds::WorldSpec spec = Spec(name);
  const worlds::World w = worlds::GenerateWorld(spec, spec.seed);
  sim::LoadedModel loaded = sim::LoadModelFromString(worlds::WorldToMjcf(w), name + ".xml");
  const mjModel* m = loaded.model.get();
  sim::DataPtr d(mj_makeData(m));
  mj_forward(m, d.get());
  for (int i = 0; i < 100; ++i) mj_step(m, d.get());  // warm up
  for (auto _ : state) {
    const double t = d->time;
    for (size_t k = 0; k < w.pedestrians.size(); ++k) {
      const Eigen::Vector2d p = w.pedestrians[k].PositionAt(t);
      d->mocap_pos[3 * k] = p.x();
      d->mocap_pos[3 * k + 1] = p.y();
    }
    mj_step(m, d.get());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ngeom"] = m->ngeom;
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

#define SWS_WORLD_BENCHMARKS(name)                                                          \
  BENCHMARK_CAPTURE(BM_GenerateWorld, name, #name)->Unit(benchmark::kMillisecond);          \
  BENCHMARK_CAPTURE(BM_GenerateAndWriteMjcf, name, #name)->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(BM_LoadModel, name, #name)->Unit(benchmark::kMillisecond);              \
  BENCHMARK_CAPTURE(BM_StepWorld, name, #name)->Unit(benchmark::kMicrosecond);

SWS_WORLD_BENCHMARKS(tiny)
SWS_WORLD_BENCHMARKS(lehigh_loop)
SWS_WORLD_BENCHMARKS(second_block)
SWS_WORLD_BENCHMARKS(city)

}  // namespace
}  // namespace sws

BENCHMARK_MAIN();
