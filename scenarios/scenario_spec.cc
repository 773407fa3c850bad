#include "scenarios/scenario_spec.h"

#include <fmt/format.h>

#include "stack/common/error.h"
#include "worlds/world_generator.h"

namespace sws::scenarios {

worlds::WorldSpec ScenarioWorldChanges::AppliedTo(worlds::WorldSpec spec) const {
  if (bagged_meters >= 0) spec.scene.bagged_meters = bagged_meters;
  if (standing_pedestrians >= 0) spec.pedestrians.standing = standing_pedestrians;
  if (walking_pedestrians >= 0) spec.pedestrians.walking = walking_pedestrians;
  spec.changes = trees;
  return spec;
}

LoadedScenario LoadScenario(const std::filesystem::path& file, const std::vector<uint64_t>& world_seeds,
                            const std::string& world_spec) {
  LoadedScenario s;
  s.file = file;
  s.spec = LoadConfigFile<ScenarioSpec>(file);
  // From the command line, a path is the caller's, not relative to the scenario.
  if (!world_spec.empty())
    s.spec.world.spec = world_spec.find('/') != std::string::npos || world_spec.ends_with(".yaml")
                            ? std::filesystem::absolute(world_spec).string()
                            : world_spec;
  const std::string source = file.string();
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw InputError(fmt::format("{}: {}: {}", source, key, message));
  };
  // A path names a spec file relative to the scenario; a bare name a shipped world.
  const std::string& w = s.spec.world.spec;
  s.world_file = w.find('/') != std::string::npos || w.ends_with(".yaml") ? file.parent_path() / w : worlds::WorldSpecPath(w);
  if (!std::filesystem::is_regular_file(s.world_file))
    fail("world.spec", fmt::format("'{}' is neither a shipped world (worlds/*.yaml) nor a file ({} does not exist)", w,
                                   s.world_file.string()));
  s.world_seeds = !world_seeds.empty() ? world_seeds : s.spec.world.seeds;
  if (s.world_seeds.empty()) s.world_seeds = {worlds::LoadWorldSpec(s.world_file).seed};
  for (size_t i = 0; i < s.world_seeds.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (s.world_seeds[i] == s.world_seeds[j]) fail("world.seeds", fmt::format("world seed {} is listed twice", s.world_seeds[i]));
  if (s.spec.drive.directions.empty() && s.spec.map.source != "pipeline")
    fail("drive.directions", "needs at least one of forward, reverse (none: the pipeline's map alone)");
  if (s.spec.localization.landmark_fractions.empty()) fail("localization.landmark_fractions", "needs at least one fraction");
  if (s.spec.localization.seeds.empty()) fail("localization.seeds", "needs at least one seed");
  if (s.spec.drive.route != "loop" && s.spec.drive.laps != 1) fail("drive.laps", "laps are for route: loop only");
  return s;
}

}  // namespace sws::scenarios
