#include "worlds/world_spec.h"

#include <gtest/gtest.h>

namespace sws::worlds {
namespace {

const char* kMinimal = "name: t\norigin: {latitude_deg: 40.6, longitude_deg: -75.4}\n";

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseWorldSpec(yaml, "spec.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WorldSpec, MinimalSpecTakesDefaults) {
  const WorldSpec s = ParseWorldSpec(kMinimal, "spec.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.grid.blocks_x, 3);
  EXPECT_EQ(s.loop.last_block, (std::vector<int>{2, 1}));
}

TEST(WorldSpec, BadInputNamesFileLineAndKey) {
  const std::string base = kMinimal;
  std::string e = ErrorOf(base + "grid:\n  sidwalk_width_m: 3\n");
  EXPECT_NE(e.find("spec.yaml:4:3: unknown key 'grid.sidwalk_width_m'"), std::string::npos) << e;
  e = ErrorOf(base + "grid:\n  sidewalk_width_m: -1\n");
  EXPECT_NE(e.find("spec.yaml:4:21: grid.sidewalk_width_m: -1 is out of range"), std::string::npos) << e;
  e = ErrorOf(base + "terrain:\n  row_grades: [0.05, 0.25]\n");
  EXPECT_NE(e.find("terrain.row_grades[1]: 0.25 is out of range [-0.2, 0.2]"), std::string::npos) << e;
  e = ErrorOf("origin: {latitude_deg: 40.6, longitude_deg: -75.4}\n");
  EXPECT_NE(e.find("missing required key 'name'"), std::string::npos) << e;
}

TEST(WorldSpec, RelationsBetweenFieldsAreChecked) {
  const std::string base = kMinimal;
  EXPECT_NE(ErrorOf(base + "grid: {blocks_x: 2, ns_street_names: [a, b]}\n").find("expected blocks_x + 1 = 3"), std::string::npos);
  EXPECT_NE(ErrorOf(base + "loop: {first_block: [0, 0], last_block: [5, 0]}\n").find("outside the 3 x 2 grid"), std::string::npos);
  EXPECT_NE(ErrorOf(base + "closures: [{between: [1, 2]}]\n").find("destination 1 does not exist"), std::string::npos);
  EXPECT_NE(ErrorOf(base + "poles: {tree: {radius_min_m: 0.3, radius_max_m: 0.1}}\n").find("poles.tree.radius_max_m"), std::string::npos);
}

}  // namespace sws::worlds
