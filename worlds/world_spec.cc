#include "worlds/world_spec.h"

#include <fmt/format.h>

namespace sws::worlds {
namespace {

constexpr auto Check = CheckConfig;

void CheckRange(const std::string& source, const std::string& key, double min, double max) {
  Check(min <= max, source, key, fmt::format("minimum {} is above maximum {}", min, max));
}

void CheckBlock(const std::string& source, const std::string& key, const std::vector<int>& b,
                const GridSpec& grid) {
  Check(b.size() == 2, source, key, "expected [column, row]");
  Check(b[0] < grid.blocks_x && b[1] < grid.blocks_y, source, key,
        fmt::format("block [{}, {}] is outside the {} x {} grid", b[0], b[1], grid.blocks_x, grid.blocks_y));
}

void Validate(WorldSpec& spec, const std::string& src) {
  const GridSpec& g = spec.grid;
  Check(g.block_widths_m.empty() || static_cast<int>(g.block_widths_m.size()) == g.blocks_x, src,
        "grid.block_widths_m", fmt::format("has {} values, expected blocks_x = {}", g.block_widths_m.size(), g.blocks_x));
  Check(g.block_depths_m.empty() || static_cast<int>(g.block_depths_m.size()) == g.blocks_y, src,
        "grid.block_depths_m", fmt::format("has {} values, expected blocks_y = {}", g.block_depths_m.size(), g.blocks_y));
  Check(g.ns_street_names.empty() || static_cast<int>(g.ns_street_names.size()) == g.blocks_x + 1, src,
        "grid.ns_street_names", fmt::format("has {} names, expected blocks_x + 1 = {}", g.ns_street_names.size(), g.blocks_x + 1));
  Check(g.ew_street_names.empty() || static_cast<int>(g.ew_street_names.size()) == g.blocks_y + 1, src,
        "grid.ew_street_names", fmt::format("has {} names, expected blocks_y + 1 = {}", g.ew_street_names.size(), g.blocks_y + 1));
  const double min_block = std::min(g.block_widths_m.empty() ? g.block_width_m : *std::min_element(g.block_widths_m.begin(), g.block_widths_m.end()),
                                    g.block_depths_m.empty() ? g.block_depth_m : *std::min_element(g.block_depths_m.begin(), g.block_depths_m.end()));
  Check(2 * g.sidewalk_width_m + 4.0 < min_block, src, "grid.sidewalk_width_m",
        fmt::format("{} m sidewalks leave no lot inside a {} m block", g.sidewalk_width_m, min_block));
  for (size_t i = 0; i < g.park_blocks.size(); ++i) CheckBlock(src, fmt::format("grid.park_blocks[{}]", i), g.park_blocks[i], g);

  Check(static_cast<int>(spec.terrain.row_grades.size()) <= g.blocks_y, src, "terrain.row_grades",
        fmt::format("has {} grades for {} block rows", spec.terrain.row_grades.size(), g.blocks_y));
  Check(static_cast<int>(spec.terrain.column_grades.size()) <= g.blocks_x, src, "terrain.column_grades",
        fmt::format("has {} grades for {} block columns", spec.terrain.column_grades.size(), g.blocks_x));

  LoopSpec& loop = spec.loop;
  if (loop.last_block.empty()) loop.last_block = {g.blocks_x - 1, g.blocks_y - 1};
  CheckBlock(src, "loop.first_block", loop.first_block, g);
  CheckBlock(src, "loop.last_block", loop.last_block, g);
  Check(loop.first_block[0] <= loop.last_block[0] && loop.first_block[1] <= loop.last_block[1], src,
        "loop.last_block", "must be north-east of (or equal to) loop.first_block");
  Check(loop.offset_from_curb_m < g.sidewalk_width_m, src, "loop.offset_from_curb_m",
        fmt::format("{} m is not on a {} m sidewalk", loop.offset_from_curb_m, g.sidewalk_width_m));
  Check(loop.polygon_m.empty() || loop.polygon_m.size() >= 3, src, "loop.polygon_m", "needs at least 3 vertices");
  for (size_t i = 0; i < loop.polygon_m.size(); ++i) {
    Check(loop.polygon_m[i].size() == 2, src, fmt::format("loop.polygon_m[{}]", i), "expected [x, y]");
  }

  for (const auto& [name, t] : {std::pair{"tree", &spec.poles.tree}, {"parking_meter", &spec.poles.parking_meter},
                                 {"lamp_post", &spec.poles.lamp_post}, {"street_sign", &spec.poles.street_sign},
                                 {"fire_hydrant", &spec.poles.fire_hydrant}}) {
    CheckRange(src, fmt::format("poles.{}.radius_max_m", name), t->radius_min_m, t->radius_max_m);
    CheckRange(src, fmt::format("poles.{}.height_max_m", name), t->height_min_m, t->height_max_m);
    Check(t->inset_m + t->radius_max_m < g.sidewalk_width_m, src, fmt::format("poles.{}.inset_m", name),
          "puts poles off the sidewalk");
  }
  const SceneSpec& s = spec.scene;
  CheckRange(src, "scene.building_width_max_m", s.building_width_min_m, s.building_width_max_m);
  CheckRange(src, "scene.building_height_max_m", s.building_height_min_m, s.building_height_max_m);
  CheckRange(src, "pedestrians.speed_max_mps", spec.pedestrians.speed_min_mps, spec.pedestrians.speed_max_mps);

  for (size_t i = 0; i < spec.closures.size(); ++i) {
    const auto& c = spec.closures[i];
    const std::string key = fmt::format("closures[{}].between", i);
    Check(c.between.size() == 2, src, key, "expected two destination numbers");
    for (int d : c.between) {
      Check(d <= static_cast<int>(spec.destinations.size()), src, key,
            fmt::format("destination {} does not exist (there are {})", d, spec.destinations.size()));
    }
    Check(c.between[0] != c.between[1], src, key, "the two destinations must differ");
  }
}

}  // namespace

WorldSpec ParseWorldSpec(std::string_view yaml, const std::string& source_name) {
  ConfigReader reader = ConfigReader::Parse(yaml, source_name);
  WorldSpec spec;
  reader.ReadInto(spec);
  Validate(spec, source_name);
  return spec;
}

WorldSpec LoadWorldSpec(const std::filesystem::path& file) {
  WorldSpec spec = LoadConfigFile<WorldSpec>(file);
  Validate(spec, file.string());
  return spec;
}

}  // namespace sws::worlds
