// Running a scenario (`sws run`, docs/scenarios.md): in each of its worlds (one spec, several
// world seeds), generate the world; make the map (record the trike's lap and build it with the
// mapping pipeline, or take the world's poles); add the scenario's false landmarks; record the
// chair's drives; localize every drive at every landmark fraction and seed (`jobs` at a time);
// and summarize per world and fraction, and per fraction over the worlds: the paper's 1D error at
// the reference landmarks pooled over runs, position errors, lost events and localization failures.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/scenario_spec.h"
#include "stack/io/output_files.h"

namespace sws::scenarios {

struct ScenarioRun {
  uint64_t world_seed = 0;
  std::string drive;  // "drive_1_forward", ...
  double landmark_fraction = 1.0;
  uint64_t seed = 1;  // the localization's: the filter's draws and the landmark subset
  nlohmann::ordered_json metrics;  // LocalizeRun's
  std::vector<double> one_d_errors_m;
  std::vector<Eigen::Vector2d> estimate_xy;  // the localized base position at each update (map frame, m)
};

// One landmark fraction, over the runs in one world or (world_seed empty) in every world.
struct FractionSummary {
  std::optional<uint64_t> world_seed;
  double landmark_fraction = 1.0;
  int runs = 0;
  std::vector<double> one_d_errors_m;  // pooled over the runs
  double median_1d_m = 0, p95_1d_m = 0, max_1d_m = 0;
  double rmse_m = 0;       // mean over runs
  double max_error_m = 0;  // over runs
  int lost_events = 0, localization_failures = 0, failures_flagged_lost = 0, runs_without_failure = 0;
  double lost_while_accurate_s = 0, drive_s = 0;  // summed over the runs
};

// A chair drive, and its GPS alone against the truth (paper Fig. 2: what landmarks replace).
struct DriveSummary {
  uint64_t world_seed = 0;
  std::string name;
  double distance_m = 0;
  std::vector<double> gps_errors_m;  // each valid fix's horizontal distance from the true base position
  std::vector<Eigen::Vector2d> truth_xy;  // the true base path, every 0.5 m (map frame)
  std::vector<Eigen::Vector2d> gps_xy;    // the valid fixes (map frame)
};

// One world of the scenario: its seed and its map (source, counts and, for the pipeline, the
// score against the world).
struct ScenarioWorldResult {
  uint64_t world_seed = 0;
  nlohmann::ordered_json map;
  std::string error;  // why the world could not be prepared (its recording or map failed); empty: it ran
};

struct ScenarioResult {
  std::vector<ScenarioWorldResult> worlds;  // in the order of the scenario's world seeds
  std::vector<DriveSummary> drives;
  std::vector<ScenarioRun> runs;
  std::vector<FractionSummary> by_world_fraction;  // per world, then per fraction
  std::vector<FractionSummary> by_fraction;        // per fraction, over every world
  double drive_m = 0;  // total driven by the chair over the drives
  double wall_s = 0;
};

// Stage name, done, total: for a progress bar.
using ScenarioProgress = std::function<void(const std::string& stage, double done, double total)>;

// The folder of one world's files in a scenario's output: "world_seed_<N>/".
std::string WorldFolder(uint64_t world_seed);

// Runs the scenario with `jobs` worlds and then `jobs` localizations at a time, staging into
// `out`, per world under WorldFolder(): world/ (the world's files), trike.swslog and map/
// (pipeline), drives/*.swslog, runs/<run>/trajectory.tum and health.csv. Throws InputError for
// bad input.
ScenarioResult RunScenario(const LoadedScenario& scenario, io::OutputDirectory& out, int jobs,
                           const ScenarioProgress& progress = {});

// The tables in Markdown: per world and fraction (several worlds), then per fraction over the
// worlds, beside the paper's figures; each says which worlds it is over.
std::string ScenarioTable(const LoadedScenario& scenario, const ScenarioResult& result);

// metrics.json: the scenario, its worlds and their maps, every run and the summaries.
nlohmann::ordered_json ScenarioMetrics(const LoadedScenario& scenario, const ScenarioResult& result);

}  // namespace sws::scenarios
