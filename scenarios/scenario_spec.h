// A scenario file (docs/scenarios.md): a world, the map the chair localizes on (one the mapping
// pipeline builds from a trike lap, or the world's ground truth), the chair's drives (route,
// laps, directions), and the localization runs over them (landmark fractions, false landmarks
// added to the map, seeds), read strictly: an unknown key, a value out of range or a world file
// that does not exist is an error naming the file, line and key.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/localize_run.h"
#include "stack/common/config.h"
#include "worlds/world_spec.h"

namespace sws::scenarios {

struct ScenarioMapSpec {
  std::string source = "pipeline";  // pipeline: `sws map build` on a trike lap; ground_truth: the world's poles
  uint64_t trike_seed = 1;          // the trike lap's sensor noise and driver (pipeline)
  // The trike drives on this far past the start at the end of its lap (m), so that the poles of
  // the lap's first metres are seen again and the map can close the loop there (docs/map-files.md:
  // it fixes tuning world 4, but the smoother's closure is not yet robust, and it broke
  // validation world 1006; so 0 until it is).
  double trike_overlap_m = 0.0;

  template <class A>
  void Visit(A& a) {
    a("source", source, OneOf{{"pipeline", "ground_truth"}});
    a("trike_seed", trike_seed);
    a("trike_overlap_m", trike_overlap_m, {0.0, 1000.0});
  }
};

// The world the chair drives in, changed from the one the map was made in (the map is not):
// parking meters bagged, pedestrians added, trees cut down, planted or swapped (paper sections
// 6.3 and 7). -1 keeps the world file's value.
struct ScenarioWorldChanges {
  int bagged_meters = -1;
  int standing_pedestrians = -1;
  int walking_pedestrians = -1;
  worlds::WorldChangesSpec trees;

  template <class A>
  void Visit(A& a) {
    a("bagged_meters", bagged_meters, {-1, 10000});
    a("standing_pedestrians", standing_pedestrians, {-1, 100000});
    a("walking_pedestrians", walking_pedestrians, {-1, 100000});
    trees.Visit(a);
  }
  bool Any() const { return bagged_meters >= 0 || standing_pedestrians >= 0 || walking_pedestrians >= 0 || trees.Any(); }
  // `spec` with these changes.
  worlds::WorldSpec AppliedTo(worlds::WorldSpec spec) const;
};

struct ScenarioDriveSpec {
  std::string robot = "wheelchair";
  std::string route = "loop";                        // loop, or A:B between destinations
  int laps = 1;                                      // of the loop
  // forward (the loop counter-clockwise) and/or reverse; none: the scenario is the map alone
  std::vector<std::string> directions = {"forward"};
  uint64_t seed = 1;                                 // of the first drive; each further drive adds one
  // Sensors the localization does not use, not simulated (saves time and disk).
  std::vector<std::string> sensors_off = {"tof_left", "tof_right"};
  ScenarioWorldChanges world_changes;

  template <class A>
  void Visit(A& a) {
    a("robot", robot);
    a("route", route);
    a("laps", laps, {1, 1000});
    a("directions", directions, OneOf{{"forward", "reverse"}});
    a("seed", seed);
    a("sensors_off", sensors_off);
    a("world_changes", world_changes);
  }
};

struct ScenarioLocalizationSpec {
  std::vector<double> landmark_fractions = {1.0};  // share of the map's landmarks kept (each its own run)
  double false_landmark_fraction = 0.0;            // false landmarks added, as a share of the map's count
  std::vector<uint64_t> seeds = {1};               // of the filter and the landmark choice (each its own run)
  LocalizeConfig config;

  template <class A>
  void Visit(A& a) {
    a("landmark_fractions", landmark_fractions, {0.0, 1.0});
    a("false_landmark_fraction", false_landmark_fraction, {0.0, 10.0});
    a("seeds", seeds);
    a("config", config);
  }
};

// The worlds: one spec, generated with each world seed (the layout of poles, buildings and
// walkers); every map, drive and localization of the scenario runs in each of them.
struct ScenarioWorldSpec {
  std::string spec;              // a shipped world's name (worlds/NAME.yaml) or a spec file, relative to the scenario
  std::vector<uint64_t> seeds;   // world seeds; empty: the spec's own

  template <class A>
  void Visit(A& a) {
    a.Required("spec", spec);
    a("seeds", seeds);
  }
};

struct ScenarioSpec {
  std::string name;
  std::string description;
  ScenarioWorldSpec world;
  ScenarioMapSpec map;
  ScenarioDriveSpec drive;
  ScenarioLocalizationSpec localization;

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("description", description);
    a.Required("world", world);
    a("map", map);
    a("drive", drive);
    a("localization", localization);
  }
};

struct LoadedScenario {
  ScenarioSpec spec;
  std::filesystem::path file;
  std::filesystem::path world_file;  // resolved
  std::vector<uint64_t> world_seeds;  // resolved: the file's, or the spec's own seed
};

// Reads and checks a scenario file; throws InputError naming file, line and key. `world_seeds`
// and `world_spec`, when given, replace the file's (a tuning or validation set, another world,
// from the command line).
LoadedScenario LoadScenario(const std::filesystem::path& file, const std::vector<uint64_t>& world_seeds = {},
                            const std::string& world_spec = "");

}  // namespace sws::scenarios
