// Recording a drive: a robot driven by the route driver around a world's loop (or from one
// destination to another) with every sensor on, written to a .swslog. What `sws sim record` runs.
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sim/driving/route_driver.h"
#include "sim/simulation/simulation.h"
#include "worlds/world_spec.h"

namespace sws::scenarios {

struct RecordOptions {
  std::filesystem::path world_file;
  std::optional<worlds::WorldSpec> world_spec;  // when set, the world instead of world_file's (named in messages)
  std::string robot = "wheelchair";  // name or robot YAML path
  std::string route = "loop";        // "loop" or "A:B" (destination numbers or names)
  int laps = 1;
  double overlap_m = 0.0;  // a loop: driven on past the start at the end of the last lap
  std::vector<std::string> sensors_off;  // lidars or ToF cameras of the robot not to simulate (by name)
  bool reverse = false;
  std::optional<uint64_t> world_seed;  // the world's layout (poles, buildings, walkers); default the spec's
  uint64_t seed = 1;                   // the run's: sensor noise and the driver
  std::filesystem::path out;
  double max_sim_s = 7200.0;  // safety stop
  double max_stall_s = 600.0;  // gives up when this long (simulated) brought less than 5 m of progress
  double control_rate_hz = 50.0;
  sim::RouteDriverConfig driver;
  sim::SimulationConfig simulation;
};

struct RecordResult {
  uint64_t world_seed = 0;  // the world driven in
  double sim_s = 0.0;
  double wall_s = 0.0;
  double real_time_factor = 0.0;
  double distance_m = 0.0;  // ground-truth path length
  int64_t bytes = 0;
  int64_t messages = 0;
  int collisions = 0;           // contacts with scenery: poles, buildings, benches, bikes, posts
  int pedestrian_contacts = 0;  // pedestrians walking into the robot (they follow fixed paths)
  nlohmann::ordered_json ToJson() const;
};

// Runs the drive and writes the log (atomically: it appears only when complete). `progress`
// is called now and then with (distance driven, distance to drive). Throws InputError for bad
// options (unknown robot or destination, no route, unwritable output), and when the drive does
// not finish (max_sim_s, max_stall_s): the error says where the driver is, and what was recorded
// is kept at UnfinishedLogPath(out), a complete log of the drive up to there (to replay or render).
RecordResult RecordRun(const RecordOptions& options, const std::function<void(double, double)>& progress = {});

// "drive.swslog" -> "drive.unfinished.swslog", beside it.
std::filesystem::path UnfinishedLogPath(const std::filesystem::path& out);

}  // namespace sws::scenarios
