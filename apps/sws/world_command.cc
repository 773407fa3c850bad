// sws world generate | render
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>

#include "apps/sws/commands.h"
#include "sim/plot/image.h"
#include "sim/render/world_views.h"
#include "stack/io/output_files.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_files.h"
#include "worlds/world_generator.h"
#include "worlds/world_spec.h"

namespace sws::app {
namespace {

struct GenerateOptions {
  std::string spec_file;
  std::string out_dir;
  std::optional<uint64_t> seed;
  std::optional<double> anchor_sigma_m;  // replaces the spec's anchors.sigma_m
};

void RunGenerate(const GenerateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  worlds::WorldSpec spec = worlds::LoadWorldSpec(o.spec_file);
  if (o.anchor_sigma_m) spec.anchors.sigma_m = *o.anchor_sigma_m;
  const uint64_t seed = o.seed.value_or(spec.seed);
  const worlds::World world = worlds::GenerateWorld(spec, seed);
  const std::string mjcf = worlds::WorldToMjcf(world);
  nlohmann::ordered_json summary = worlds::WorldSummary(world);
  const double generate_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  io::OutputDirectory out(o.out_dir);
  out.Add("world.xml", mjcf);
  out.Add("landmarks.geojson", worlds::LandmarksGeoJson(world).dump(1) + "\n");
  out.Add("route.geojson", worlds::RouteGeoJson(world).dump(1) + "\n");
  out.Add("distractors.geojson", worlds::DistractorsGeoJson(world).dump(1) + "\n");
  out.Add("anchors.yaml", worlds::AnchorsYaml(world));
  out.Add("world.json", summary.dump(2) + "\n");
  out.Commit();
  spdlog::info("generated {} in {:.3f} s", spec.name, generate_s);

  std::printf("world %s (world seed %llu) -> %s/\n", spec.name.c_str(), static_cast<unsigned long long>(seed), o.out_dir.c_str());
  std::printf("  loop %.1f m, %zu crossings, %zu destinations, max grade %.1f %%\n", world.loop_length_m,
              world.crossings.size(), world.route.destinations.size(), 100 * world.MaxGrade());
  std::string types;
  for (auto& [k, v] : summary["landmark_count_by_type"].items()) types += fmt::format(" {} {},", k, v.get<int>());
  types.pop_back();
  std::printf("  %zu pole landmarks:%s\n", world.poles.size(), types.c_str());
  std::string distractors;
  for (auto& [k, v] : summary["distractor_count_by_type"].items()) {
    if (v.get<int>() > 0) distractors += fmt::format(" {} {},", k, v.get<int>());
  }
  if (!distractors.empty()) distractors.pop_back();
  std::printf("  distractors:%s\n", distractors.c_str());
  std::printf("  %d geoms, %zu route nodes, %zu route edges, generated in %.2f s\n", worlds::GeomCount(world),
              world.route.nodes.size(), world.route.edges.size(), generate_s);
}

struct RenderOptions {
  std::string spec_file;
  std::string out_file;
  std::optional<uint64_t> seed;
  sim::WorldViewOptions view;
};

void RunRender(const RenderOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const worlds::World world = worlds::LoadAndGenerateWorld(o.spec_file, o.seed);
  const worlds::WorldSpec& spec = world.spec;
  const sim::Image image = sim::RenderWorldView(world, o.view);
  sim::WritePng(image, o.out_file);
  std::printf("%s view of %s (%dx%d) -> %s in %.1f s\n", o.view.view.c_str(), spec.name.c_str(), image.width,
              image.height, o.out_file.c_str(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

}  // namespace

void AddWorldCommand(CLI::App& app) {
  CLI::App* world = app.add_subcommand("world", "Generate and render procedural sidewalk worlds");
  world->require_subcommand(1);

  auto generate = std::make_shared<GenerateOptions>();
  CLI::App* gen = world->add_subcommand("generate", "Generate a world: DIR/world.xml, landmarks.geojson, route.geojson, distractors.geojson, anchors.yaml, world.json");
  gen->add_option("spec", generate->spec_file, "World spec YAML (e.g. worlds/lehigh_loop.yaml)")->required();
  gen->add_option("--out", generate->out_dir, "Output folder (created if missing)")->required();
  gen->add_option("--world-seed", generate->seed, "World seed: the layout of poles, buildings and walkers (default: the spec's seed)");
  gen->add_option("--anchor-sigma", generate->anchor_sigma_m,
                  "Std. dev. of the anchors' satellite-click error per axis (m; default: the spec's anchors.sigma_m, 0.3)")
      ->check(CLI::Range(0.0, 10.0));
  gen->callback([generate] { RunGenerate(*generate); });

  auto render = std::make_shared<RenderOptions>();
  CLI::App* ren = world->add_subcommand("render", "Render a world off-screen to PNG: a top-down map or a street view");
  ren->add_option("spec", render->spec_file, "World spec YAML")->required();
  ren->add_option("--out", render->out_file, "Output PNG file")->required();
  ren->add_option("--view", render->view.view, "top (map with poles by type, route, destinations) or street")
      ->check(CLI::IsMember({"top", "street"}))
      ->capture_default_str();
  ren->add_option("--width", render->view.width, "Image width in pixels")->check(CLI::Range(64, 4096))->capture_default_str();
  ren->add_option("--height", render->view.height, "Image height in pixels")->check(CLI::Range(64, 4096))->capture_default_str();
  ren->add_option("--at", render->view.street_loop_fraction, "Street view position along the loop, in [0, 1)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  ren->add_option("--frame", render->view.frame, "Top view extent: loop (the loop and its surroundings) or world")
      ->check(CLI::IsMember({"loop", "world"}))
      ->capture_default_str();
  ren->add_option("--world-seed", render->seed, "World seed (default: the spec's seed)");
  ren->callback([render] { RunRender(*render); });
}

}  // namespace sws::app
