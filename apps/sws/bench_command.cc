// sws bench raycast
#include <cstdio>
#include <memory>

#include "apps/sws/commands.h"
#include "sim/model/model_loader.h"
#include "sim/raycast/raycast_benchmark.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_generator.h"

namespace sws::app {
namespace {

struct RaycastOptions {
  std::string world = "worlds/lehigh_loop.yaml";
  sim::LoopScanOptions scan;
};

void RunRaycast(const RaycastOptions& o) {
  const worlds::World world = worlds::LoadAndGenerateWorld(o.world);
  const worlds::WorldSpec& spec = world.spec;
  sim::LoadedModel loaded = sim::LoadModelFromString(worlds::WorldToMjcf(world), spec.name + ".xml");
  sim::DataPtr d(mj_makeData(loaded.model.get()));
  const std::vector<sim::Ray> rays = sim::LoopScanRays(world, o.scan);
  std::printf("world %s: %d geoms; %zu rays: UTM-30LX scans of %d beams every %.1f m along the %.0f m loop\n",
              spec.name.c_str(), loaded.model->ngeom, rays.size(), o.scan.beams, o.scan.pose_spacing_m, world.loop_length_m);
  std::fflush(stdout);
  const sim::RaycastBenchmarkResult r = sim::RunRaycastBenchmark(loaded.model.get(), d.get(), rays);
  std::printf("mj_ray    %8.3f Mrays/s\nRayCaster %8.3f Mrays/s (tree build %.1f ms)\nspeedup %.1fx, %lld mismatches on %lld rays\n",
              r.mj_ray_mrays_per_s, r.fast_mrays_per_s, r.build_ms, r.speedup, static_cast<long long>(r.mismatches),
              static_cast<long long>(r.rays));
  std::printf("%s\n", sim::ToJson(r).dump().c_str());
}

}  // namespace

void AddBenchCommand(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "Speed benchmarks (one core)");
  bench->require_subcommand(1);
  auto o = std::make_shared<RaycastOptions>();
  CLI::App* ray = bench->add_subcommand("raycast", "mj_ray against the BVH ray caster on the same lidar rays; last line JSON");
  ray->add_option("--world", o->world, "World spec YAML")->capture_default_str();
  ray->add_option("--spacing", o->scan.pose_spacing_m, "Metres of loop between scans")->check(CLI::Range(0.05, 1000.0))->capture_default_str();
  ray->callback([o] { RunRaycast(*o); });
}

}  // namespace sws::app
