// Running a scenario (`sws run`, docs/scenarios.md): generate the world; make the map (record the
// trike's lap and build it with the mapping pipeline, or take the world's poles); add the
// scenario's false landmarks; record the chair's drives; localize every drive at every landmark
// fraction and seed (two at a time); and summarize per fraction: the paper's 1D error at the
// reference landmarks pooled over runs, position errors, lost events and localization failures.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenarios/scenario_spec.h"
#include "stack/io/output_files.h"

namespace sws::scenarios {

struct ScenarioRun {
  std::string drive;  // "drive_1_forward", ...
  double landmark_fraction = 1.0;
  uint64_t seed = 1;
  nlohmann::ordered_json metrics;  // LocalizeRun's
  std::vector<double> one_d_errors_m;
  std::vector<Eigen::Vector2d> estimate_xy;  // the localized base position at each update (map frame, m)
};

struct FractionSummary {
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
  std::string name;
  double distance_m = 0;
  std::vector<double> gps_errors_m;  // each valid fix's horizontal distance from the true base position
  std::vector<Eigen::Vector2d> truth_xy;  // the true base path, every 0.5 m (map frame)
  std::vector<Eigen::Vector2d> gps_xy;    // the valid fixes (map frame)
};

struct ScenarioResult {
  std::vector<DriveSummary> drives;
  nlohmann::ordered_json map;  // the map's score against the world (pipeline) and its counts
  std::vector<ScenarioRun> runs;
  std::vector<FractionSummary> by_fraction;
  double drive_m = 0;  // total driven by the chair over the drives
  double wall_s = 0;
};

// Stage name, done, total: for a progress bar.
using ScenarioProgress = std::function<void(const std::string& stage, double done, double total)>;

// Runs the scenario with `jobs` localizations at a time, staging into `out`: world/ (the world's
// files), trike.swslog and map/ (pipeline), drives/*.swslog, runs/<run>/trajectory.tum and health.csv. Throws
// InputError for bad input.
ScenarioResult RunScenario(const LoadedScenario& scenario, io::OutputDirectory& out, int jobs,
                           const ScenarioProgress& progress = {});

// The per-fraction table in Markdown, beside the paper's figures.
std::string ScenarioTable(const LoadedScenario& scenario, const ScenarioResult& result);

// metrics.json: the scenario, the map, every run and the per-fraction summary.
nlohmann::ordered_json ScenarioMetrics(const LoadedScenario& scenario, const ScenarioResult& result);

}  // namespace sws::scenarios
