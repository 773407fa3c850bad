#include "scenarios/scenario_spec.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace sws::scenarios {
namespace {

// Every shipped scenario loads, so none of them rots; each names its worlds.
TEST(ScenarioSpec, EveryShippedScenarioLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SWS_SOURCE_DIR) / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const LoadedScenario s = LoadScenario(entry.path());
    EXPECT_FALSE(s.world_seeds.empty());
    EXPECT_TRUE(std::filesystem::is_regular_file(s.world_file));
    ++loaded;
  }
  EXPECT_GE(loaded, 9);
}

// Seeds from the command line replace the file's.
TEST(ScenarioSpec, WorldSeedsGivenReplaceTheFiles) {
  const std::filesystem::path file = std::filesystem::path(SWS_SOURCE_DIR) / "scenarios" / "localization_dropout.yaml";
  EXPECT_EQ(LoadScenario(file).world_seeds, std::vector<uint64_t>({1}));
  EXPECT_EQ(LoadScenario(file, {1001, 1002}).world_seeds, std::vector<uint64_t>({1001, 1002}));
}

}  // namespace
}  // namespace sws::scenarios
