// mj_ray against RayCaster (sim/raycast) on UTM-30LX scans along a world's sidewalk loop: both
// throughputs on one thread, in one run, on the same rays, and the number of mismatching answers.
// Run: build/bin/raycast_benchmark [--world worlds/city.yaml] [--seed N] [--spacing 1.0]
// The last line printed is one JSON object: rays, mismatches, mj_ray_mrays_per_s,
// fast_mrays_per_s, speedup (then hits, ngeom, build_ms, timings).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "sim/model/model_loader.h"
#include "sim/raycast/raycast_benchmark.h"
#include "stack/common/error.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_generator.h"

int main(int argc, char** argv) {
  CLI::App app{"mj_ray vs RayCaster on UTM-30LX scans along a world's sidewalk loop"};
  std::string world_file = std::string(SWS_SOURCE_DIR) + "/worlds/lehigh_loop.yaml";
  int64_t seed = -1;
  sws::sim::LoopScanOptions scan;
  app.add_option("--world", world_file, "world spec (YAML)");
  app.add_option("--seed", seed, "world seed (default: the spec's)");
  app.add_option("--spacing", scan.pose_spacing_m, "metres of loop between scans")->check(CLI::Range(0.05, 1000.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const sws::worlds::WorldSpec spec = sws::worlds::LoadWorldSpec(world_file);
    const sws::worlds::World world =
        sws::worlds::GenerateWorld(spec, seed >= 0 ? static_cast<uint64_t>(seed) : spec.seed);
    sws::sim::LoadedModel loaded = sws::sim::LoadModelFromString(sws::worlds::WorldToMjcf(world), spec.name + ".xml");
    const mjModel* m = loaded.model.get();
    sws::sim::DataPtr d(mj_makeData(m));
    const std::vector<sws::sim::Ray> rays = sws::sim::LoopScanRays(world, scan);
    std::printf("world %s: %d geoms, loop %.0f m, %zu rays (%zu scans of %d beams)\n", spec.name.c_str(), m->ngeom,
                world.loop_length_m, rays.size(), rays.size() / scan.beams, scan.beams);
    std::fflush(stdout);
    const sws::sim::RaycastBenchmarkResult r = sws::sim::RunRaycastBenchmark(m, d.get(), rays);
    std::printf("mj_ray    %8.3f Mrays/s (%.2f s)\nRayCaster %8.3f Mrays/s (%.3f s per pass, build %.1f ms)\n",
                r.mj_ray_mrays_per_s, r.mj_ray_seconds, r.fast_mrays_per_s, r.fast_seconds, r.build_ms);
    std::printf("speedup %.1fx, %lld hits, %lld mismatches\n", r.speedup, static_cast<long long>(r.hits),
                static_cast<long long>(r.mismatches));
    std::printf("%s\n", sws::sim::ToJson(r).dump().c_str());
    return 0;
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
