// WorldSpec: the YAML description of a procedural sidewalk world. With a seed it determines the
// generated World exactly. Every field has a default; see docs/world-spec.md for the meaning of
// each key and worlds/*.yaml for the shipped worlds.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/map_frame.h"
#include "worlds/world_changes.h"

namespace sws::worlds {

// A rectangular grid of city blocks separated by streets. Block sizes are curb to curb.
struct GridSpec {
  int blocks_x = 3;                      // columns, west to east
  int blocks_y = 2;                      // rows, south to north
  double block_width_m = 92.0;           // east-west size of every column ...
  std::vector<double> block_widths_m;    // ... unless given per column
  double block_depth_m = 83.0;           // north-south size of every row ...
  std::vector<double> block_depths_m;    // ... unless given per row
  double street_width_m = 12.0;          // curb to curb
  double sidewalk_width_m = 3.0;         // curb to property line
  double curb_height_m = 0.15;
  double margin_m = 15.0;                // open ground beyond the outer streets
  std::vector<std::string> ns_street_names;  // blocks_x + 1 names, west to east
  std::vector<std::string> ew_street_names;  // blocks_y + 1 names, south to north
  std::vector<std::vector<int>> park_blocks;  // [column, row] of blocks without buildings

  template <class A>
  void Visit(A& a) {
    a("blocks_x", blocks_x, {1, 40});
    a("blocks_y", blocks_y, {1, 40});
    a("block_width_m", block_width_m, {20.0, 400.0});
    a("block_widths_m", block_widths_m, {20.0, 400.0});
    a("block_depth_m", block_depth_m, {20.0, 400.0});
    a("block_depths_m", block_depths_m, {20.0, 400.0});
    a("street_width_m", street_width_m, {4.0, 60.0});
    a("sidewalk_width_m", sidewalk_width_m, {1.2, 10.0});
    a("curb_height_m", curb_height_m, {0.0, 0.3});
    a("margin_m", margin_m, {0.0, 200.0});
    a("ns_street_names", ns_street_names);
    a("ew_street_names", ew_street_names);
    a("park_blocks", park_blocks, {0, 40});
  }
};

// Terrain: elevation = sum of piecewise-linear profiles in x and y. Grades (rise per metre) apply
// across each block's interior between its property lines; street bands and the sidewalks
// beside them stay level, as on a hillside grid where east-west streets follow the contours.
struct TerrainSpec {
  double base_elevation_m = 0.0;
  std::vector<double> row_grades;     // per block row, northwards; missing rows are level
  std::vector<double> column_grades;  // per block column, eastwards

  template <class A>
  void Visit(A& a) {
    a("base_elevation_m", base_elevation_m, {-100.0, 3000.0});
    a("row_grades", row_grades, {-0.20, 0.20});
    a("column_grades", column_grades, {-0.20, 0.20});
  }
};

// The sidewalk loop the mapping trike and the chair drive: around a rectangle of blocks at a fixed
// offset from the curb, or a custom polygon of paths (a park loop).
struct LoopSpec {
  std::vector<int> first_block = {0, 0};  // [column, row], south-west block inside the loop
  std::vector<int> last_block;            // [column, row], north-east block; default: the last
  double offset_from_curb_m = 1.5;
  std::vector<std::vector<double>> polygon_m;  // custom loop vertices [x, y], counter-clockwise
  double path_width_m = 2.0;                   // paved width of a custom loop's path

  template <class A>
  void Visit(A& a) {
    a("first_block", first_block, {0, 40});
    a("last_block", last_block, {0, 40});
    a("offset_from_curb_m", offset_from_curb_m, {0.3, 5.0});
    a("polygon_m", polygon_m, {-5000.0, 5000.0});
    a("path_width_m", path_width_m, {1.0, 6.0});
  }
};

// One pole type's size distribution and placement parameters. What "spacing" means depends on
// the type's placement rule (see poles.h).
struct PoleTypeSpec {
  double spacing_m = 10.0;        // mean distance between neighbours along a curb side
  double spacing_jitter_m = 2.0;  // standard deviation of that distance
  double side_fraction = 1.0;     // fraction of curb sides that carry this type
  double inset_m = 0.5;           // centre distance from the curb line (or from a custom path edge)
  double radius_min_m = 0.05;
  double radius_max_m = 0.05;
  double height_min_m = 1.0;
  double height_max_m = 1.0;

  template <class A>
  void Visit(A& a) {
    a("spacing_m", spacing_m, {1.0, 500.0});
    a("spacing_jitter_m", spacing_jitter_m, {0.0, 50.0});
    a("side_fraction", side_fraction, {0.0, 1.0});
    a("inset_m", inset_m, {0.1, 5.0});
    a("radius_min_m", radius_min_m, {0.01, 0.6});
    a("radius_max_m", radius_max_m, {0.01, 0.6});
    a("height_min_m", height_min_m, {0.3, 15.0});
    a("height_max_m", height_max_m, {0.3, 15.0});
  }
};

struct PolesSpec {
  std::string placement = "loop";  // "loop": curb sides along the loop; "all": every curb side
  double min_gap_m = 0.3;          // minimum surface-to-surface gap between poles
  PoleTypeSpec tree{9.0, 3.0, 0.8, 0.75, 0.10, 0.22, 2.5, 4.0};  // height: trunk to the crown
  PoleTypeSpec parking_meter{6.5, 0.3, 0.35, 0.45, 0.04, 0.05, 1.25, 1.45};
  PoleTypeSpec lamp_post{30.0, 4.0, 1.0, 0.5, 0.08, 0.12, 4.5, 7.0};
  PoleTypeSpec street_sign{8.0, 2.0, 0.8, 0.4, 0.025, 0.035, 2.4, 3.0};
  PoleTypeSpec fire_hydrant{60.0, 15.0, 0.5, 0.5, 0.12, 0.16, 0.6, 0.8};

  template <class A>
  void Visit(A& a) {
    a("placement", placement, OneOf{{"loop", "all"}});
    a("min_gap_m", min_gap_m, {0.05, 5.0});
    a("tree", tree);
    a("parking_meter", parking_meter);
    a("lamp_post", lamp_post);
    a("street_sign", street_sign);
    a("fire_hydrant", fire_hydrant);
  }
};

// Buildings and the scenery that fooled the paper's segmentation.
struct SceneSpec {
  double building_width_min_m = 8.0;
  double building_width_max_m = 30.0;
  double building_height_min_m = 6.0;
  double building_height_max_m = 18.0;
  double building_gap_probability = 0.3;  // chance of an open gap after a building
  double setback_max_m = 1.5;              // facade distance behind the property line
  double glass_front_fraction = 0.15;      // buildings with glass fronts and mullions
  double mullion_spacing_m = 1.6;
  double fence_fraction = 0.08;            // frontage segments that are chain-link fences
  double fence_post_spacing_m = 3.0;
  int benches = 4;
  int bikes = 1;          // bikes chained to a lamp post or tree beside the loop
  int bagged_meters = 0;  // parking meters covered by bags

  template <class A>
  void Visit(A& a) {
    a("building_width_min_m", building_width_min_m, {3.0, 200.0});
    a("building_width_max_m", building_width_max_m, {3.0, 200.0});
    a("building_height_min_m", building_height_min_m, {2.5, 200.0});
    a("building_height_max_m", building_height_max_m, {2.5, 200.0});
    a("building_gap_probability", building_gap_probability, {0.0, 1.0});
    a("setback_max_m", setback_max_m, {0.0, 20.0});
    a("glass_front_fraction", glass_front_fraction, {0.0, 1.0});
    a("mullion_spacing_m", mullion_spacing_m, {0.5, 10.0});
    a("fence_fraction", fence_fraction, {0.0, 1.0});
    a("fence_post_spacing_m", fence_post_spacing_m, {1.0, 10.0});
    a("benches", benches, {0, 10000});
    a("bikes", bikes, {0, 10000});
    a("bagged_meters", bagged_meters, {0, 10000});
  }
};

struct PedestriansSpec {
  int standing = 6;
  int walking = 10;
  double speed_min_mps = 0.8;
  double speed_max_mps = 1.6;

  template <class A>
  void Visit(A& a) {
    a("standing", standing, {0, 100000});
    a("walking", walking, {0, 100000});
    a("speed_min_mps", speed_min_mps, {0.1, 3.0});
    a("speed_max_mps", speed_max_mps, {0.1, 3.0});
  }
};

struct DestinationSpec {
  std::string name;
  double loop_fraction = 0.0;  // position along the loop from its start, in [0, 1)

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a.Required("loop_fraction", loop_fraction, {0.0, 0.999999});
  }
};

// A closed stretch of sidewalk (construction): every route edge on the loop between two
// destinations, taken the short way round, is marked closed in both directions.
struct ClosureSpec {
  std::vector<int> between;  // two destination numbers (1-based, in file order)
  std::string reason = "construction";

  template <class A>
  void Visit(A& a) {
    a.Required("between", between, {1, 10000});
    a("reason", reason);
  }
};

struct RouteSpec {
  std::string coverage = "loop";  // "loop": the loop only; "all": every sidewalk and crosswalk
  double waypoint_spacing_m = 5.0;
  double sidewalk_speed_mps = 1.2;
  double crossing_speed_mps = 1.0;
  double stop_wait_s = 20.0;  // expected wait at a stop condition, part of the edge weight

  template <class A>
  void Visit(A& a) {
    a("coverage", coverage, OneOf{{"loop", "all"}});
    a("waypoint_spacing_m", waypoint_spacing_m, {1.0, 50.0});
    a("sidewalk_speed_mps", sidewalk_speed_mps, {0.1, 3.0});
    a("crossing_speed_mps", crossing_speed_mps, {0.1, 3.0});
    a("stop_wait_s", stop_wait_s, {0.0, 600.0});
  }
};

// The satellite-tagged landmarks `sws world generate` writes to anchors.yaml (paper section 4.3):
// the tree or lamp post nearest each block corner the loop passes (the paper's one per corner)
// and, between them, the one nearest every spacing_m of the loop, each clicked with sigma_m of
// error per axis. The map is registered to them: its offset is their mean error, about
// sigma_m / sqrt(count) per axis.
struct AnchorsSpec {
  double sigma_m = 0.3;
  double spacing_m = 20.0;  // 0: the corners only

  template <class A>
  void Visit(A& a) {
    a("sigma_m", sigma_m, {0.0, 100.0});
    a("spacing_m", spacing_m, {0.0, 10000.0});
  }
};

struct WorldSpec {
  std::string name;
  std::string description;
  uint64_t seed = 1;
  GeoOrigin origin;
  GridSpec grid;
  TerrainSpec terrain;
  LoopSpec loop;
  PolesSpec poles;
  SceneSpec scene;
  PedestriansSpec pedestrians;
  std::vector<DestinationSpec> destinations;
  std::vector<ClosureSpec> closures;
  RouteSpec route;
  AnchorsSpec anchors;
  WorldChangesSpec changes;  // what changed since the map was made (world_changes.h)

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("description", description);
    a("seed", seed);
    a.Required("origin", origin);
    a("grid", grid);
    a("terrain", terrain);
    a("loop", loop);
    a("poles", poles);
    a("scene", scene);
    a("pedestrians", pedestrians);
    a("destinations", destinations);
    a("closures", closures);
    a("route", route);
    a("anchors", anchors);
    a("changes", changes);
  }
};

// Loads a WorldSpec strictly (unknown keys, wrong types and out-of-range values are errors naming
// file, line and key) and checks the relations between fields. Throws InputError.
WorldSpec LoadWorldSpec(const std::filesystem::path& file);
WorldSpec ParseWorldSpec(std::string_view yaml, const std::string& source_name);

}  // namespace sws::worlds
