#include "scenarios/scenario_run.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "scenarios/false_landmarks.h"
#include "scenarios/record_run.h"
#include "stack/common/error.h"
#include "stack/common/statistics.h"
#include "stack/io/swslog_reader.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/pose.h"
#include "stack/mapping/anchors_file.h"
#include "stack/mapping/map_builder.h"
#include "stack/mapping/map_evaluation.h"
#include "stack/mapping/route_files.h"
#include "worlds/world_files.h"
#include "worlds/world_generator.h"
#include "worlds/world_spec.h"

namespace sws::scenarios {

namespace {

using nlohmann::ordered_json;

double Round(double v, double step = 1e-4) { return std::round(v / step) * step; }

// The world's poles as a map with exact positions (map source: ground_truth).
mapping::LandmarkMap TruthMap(const worlds::World& world) {
  mapping::LandmarkMap map;
  for (const worlds::Pole& p : world.poles) {
    mapping::Landmark l;
    l.id = p.id;
    l.position_m = p.position;
    l.covariance_m2.setZero();
    l.signature_m = p.radius_m;
    l.signature_sigma_m = 0.0;
    map.push_back(l);
  }
  return map;
}

mapping::GroundTruth TruthOf(const worlds::World& world) {
  mapping::GroundTruth truth;
  for (const worlds::Pole& p : world.poles) truth.poles.push_back({p.id, worlds::PoleTypeName(p.type), p.position});
  return truth;
}

// The drive's true path (a point every 0.5 m), and each valid GPS fix with its distance from the
// true base position at its time (the chair's antenna is above its base; paper Fig. 2).
void ScoreGpsAlone(const std::filesystem::path& log_file, const MapFrame& frame, DriveSummary* drive) {
  const io::LogReader log(log_file);
  if (!log.FindStream("gps") || !log.FindStream("ground_truth")) return;
  const std::vector<msgs::PoseStamped> truth = log.Read<msgs::PoseStamped>("ground_truth");
  for (const msgs::PoseStamped& p : truth) {
    const Eigen::Vector2d xy = p.parent_from_child.translation().head<2>();
    if (drive->truth_xy.empty() || (xy - drive->truth_xy.back()).norm() >= 0.5) drive->truth_xy.push_back(xy);
  }
  for (const msgs::GpsFix& fix : log.Read<msgs::GpsFix>("gps")) {
    if (!fix.valid) continue;
    const auto it = std::lower_bound(truth.begin(), truth.end(), fix.stamp,
                                     [](const msgs::PoseStamped& p, Time t) { return p.stamp < t; });
    if (it == truth.end()) continue;
    const Eigen::Vector2d xy = frame.ToMap({fix.latitude_deg, fix.longitude_deg});
    drive->gps_xy.push_back(xy);
    drive->gps_errors_m.push_back((xy - it->parent_from_child.translation().head<2>()).norm());
  }
}

std::string FractionName(double f) { return fmt::format("f{:03d}", static_cast<int>(std::lround(100 * f))); }

}  // namespace

ScenarioResult RunScenario(const LoadedScenario& scenario, io::OutputDirectory& out, int jobs,
                           const ScenarioProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const ScenarioSpec& s = scenario.spec;
  const auto report = [&](const std::string& stage, double done, double total) {
    if (progress) progress(stage, done, total);
  };
  const worlds::WorldSpec world_spec = worlds::LoadWorldSpec(scenario.world_file);
  const worlds::World world = worlds::GenerateWorld(world_spec, world_spec.seed);
  const MapFrame frame(world_spec.origin);
  out.Add("world/landmarks.geojson", worlds::LandmarksGeoJson(world).dump(1) + "\n");
  out.Add("world/route.geojson", worlds::RouteGeoJson(world).dump(1) + "\n");
  out.Add("world/world.json", worlds::WorldSummary(world).dump(2) + "\n");
  ScenarioResult result;

  // The map.
  mapping::LandmarkMap map;
  if (s.map.source == "ground_truth") {
    map = TruthMap(world);
    result.map = {{"source", "ground_truth"}, {"landmarks", map.size()}};
  } else {
    RecordOptions trike;
    trike.world_file = scenario.world_file;
    trike.robot = "trike";
    trike.seed = s.map.trike_seed;
    trike.out = out.StagePath("trike.swslog");
    RecordRun(trike, [&](double done, double total) { report("record trike lap", done, total); });
    const std::filesystem::path anchors_file = out.StagePath("world/anchors.yaml");
    io::WriteFileAtomically(anchors_file, worlds::AnchorsYaml(world, 0.3));
    const io::LogReader log(trike.out);
    const mapping::MapBuildResult built = mapping::BuildMap(log, mapping::MapBuildConfig{}, mapping::LoadAnchors(anchors_file, frame),
                                                            [&](const std::string&, double f) { report("build map", f, 1.0); });
    map = built.v2;
    out.Add("map/landmarks_v1.geojson", mapping::LandmarkMapGeoJson(frame, built.v1, "landmark_map_v1").dump(1) + "\n");
    out.Add("map/landmarks.geojson", mapping::LandmarkMapGeoJson(frame, built.v2, "landmark_map_v2").dump(1) + "\n");
    out.Add("map/route.geojson", mapping::RouteGeoJson(frame, built.route).dump(1) + "\n");
    const mapping::LandmarkScore score = mapping::ScoreLandmarks(built.v2, TruthOf(world));
    result.map = {{"source", "pipeline"}, {"trike_seed", s.map.trike_seed}, {"landmarks", map.size()},
                  {"score_v2", mapping::ToJson(score)}};
  }
  if (s.localization.false_landmark_fraction > 0) {
    const size_t before = map.size();
    map = WithFalseLandmarks(map, world, s.localization.false_landmark_fraction, s.map.trike_seed);
    result.map["false_landmarks"] = map.size() - before;
    out.Add("map/landmarks_with_false.geojson", mapping::LandmarkMapGeoJson(frame, map, "landmark_map_v2").dump(1) + "\n");
  }

  // The chair's drives, in the world as changed since the map was made.
  std::optional<worlds::WorldSpec> drive_world;
  if (s.drive.world_changes.Any()) {
    drive_world = s.drive.world_changes.AppliedTo(world_spec);
    worlds::World changed;
    try {
      changed = worlds::GenerateWorld(*drive_world, drive_world->seed);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: drive.world_changes: {}", scenario.file.string(), e.what()));
    }
    out.Add("world_driven/landmarks.geojson", worlds::LandmarksGeoJson(changed).dump(1) + "\n");
    out.Add("world_driven/world.json", worlds::WorldSummary(changed).dump(2) + "\n");
  }
  std::vector<std::pair<std::string, std::filesystem::path>> drives;
  for (size_t i = 0; i < s.drive.directions.size(); ++i) {
    RecordOptions chair;
    chair.world_file = scenario.world_file;
    chair.world_spec = drive_world;
    chair.robot = s.drive.robot;
    chair.route = s.drive.route;
    chair.laps = s.drive.laps;
    chair.reverse = s.drive.directions[i] == "reverse";
    chair.seed = s.drive.seed + i;
    chair.sensors_off = s.drive.sensors_off;
    chair.max_sim_s = std::max(chair.max_sim_s, 1500.0 * s.drive.laps);
    const std::string name = fmt::format("drive_{}_{}", i + 1, s.drive.directions[i]);
    chair.out = out.StagePath("drives/" + name + ".swslog");
    const RecordResult r = RecordRun(chair, [&](double done, double total) {
      report(fmt::format("record {} ({}/{})", name, i + 1, s.drive.directions.size()), done, total);
    });
    result.drive_m += r.distance_m;
    drives.push_back({name, chair.out});
    result.drives.push_back({name, r.distance_m, {}, {}, {}});
    ScoreGpsAlone(chair.out, frame, &result.drives.back());
  }

  // Every drive at every fraction and seed, `jobs` at a time; results in a fixed order.
  for (const auto& [name, file] : drives)
    for (double f : s.localization.landmark_fractions)
      for (uint64_t seed : s.localization.seeds) result.runs.push_back({name, f, seed, {}, {}, {}});
  std::vector<std::string> tums(result.runs.size()), healths(result.runs.size());
  std::atomic<size_t> next{0}, done{0};
  std::mutex mutex;
  std::exception_ptr failure;
  const auto worker = [&] {
    for (size_t k; (k = next++) < result.runs.size();) {
      ScenarioRun& run = result.runs[k];
      try {
        LocalizeOptions o;
        for (const auto& [name, file] : drives)
          if (name == run.drive) o.log_file = file;
        o.map_dir = scenario.file;  // named in messages
        o.map = mapping::LandmarkMapFile{world_spec.origin, map};
        o.landmark_fraction = run.landmark_fraction;
        o.seed = run.seed;
        o.config = s.localization.config;
        const LocalizeResult r = LocalizeRun(o);
        run.metrics = r.metrics;
        run.one_d_errors_m = r.one_d_errors_m;
        for (const LocalizedPose& p : r.trajectory) run.estimate_xy.push_back(p.map_from_base.translation());
        tums[k] = TrajectoryTum(r.trajectory);
        healths[k] = HealthCsv(r.trajectory);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
      }
      report("localize", static_cast<double>(++done), static_cast<double>(result.runs.size()));
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
  for (size_t k = 0; k < result.runs.size(); ++k) {
    const ScenarioRun& run = result.runs[k];
    const std::string dir = fmt::format("runs/{}_{}_s{}/", run.drive, FractionName(run.landmark_fraction), run.seed);
    out.Add(dir + "trajectory.tum", tums[k]);
    out.Add(dir + "health.csv", healths[k]);
  }

  // Per fraction, pooled over drives and seeds.
  for (double f : s.localization.landmark_fractions) {
    FractionSummary sum;
    sum.landmark_fraction = f;
    for (const ScenarioRun& run : result.runs) {
      if (run.landmark_fraction != f) continue;
      ++sum.runs;
      sum.one_d_errors_m.insert(sum.one_d_errors_m.end(), run.one_d_errors_m.begin(), run.one_d_errors_m.end());
      sum.rmse_m += run.metrics["rmse_m"].get<double>();
      sum.max_error_m = std::max(sum.max_error_m, run.metrics["max_error_m"].get<double>());
      sum.lost_events += run.metrics["lost_events"].get<int>();
      sum.failures_flagged_lost += run.metrics["failures_flagged_lost"].get<int>();
      sum.lost_while_accurate_s += run.metrics["lost_while_accurate_s"].get<double>();
      sum.drive_s += run.metrics["duration_s"].get<double>();
      const int failures = run.metrics["localization_failures"].get<int>();
      sum.localization_failures += failures;
      sum.runs_without_failure += failures == 0;
    }
    sum.rmse_m /= std::max(1, sum.runs);
    if (!sum.one_d_errors_m.empty()) {
      sum.median_1d_m = Median(sum.one_d_errors_m);
      sum.p95_1d_m = Quantile(sum.one_d_errors_m, 0.95);
      sum.max_1d_m = *std::max_element(sum.one_d_errors_m.begin(), sum.one_d_errors_m.end());
    }
    result.by_fraction.push_back(sum);
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string ScenarioTable(const LoadedScenario& scenario, const ScenarioResult& result) {
  const int false_landmarks = result.map.value("false_landmarks", 0);
  std::string t = fmt::format("scenario {}: {} drive(s), {:.0f} m; map: {} ({} landmarks{})\n\n", scenario.spec.name,
                              scenario.spec.drive.directions.size(), result.drive_m, result.map["source"].get<std::string>(),
                              result.map["landmarks"].get<int>(),
                              false_landmarks > 0 ? fmt::format(" + {} false", false_landmarks) : "");
  t += "| landmarks | runs | 1D median | 1D p95 | 1D max | RMSE (mean) | max error | failures (lost flag up) | runs without failure | lost on an accurate pose |\n";
  t += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FractionSummary& f : result.by_fraction)
    t += fmt::format("| {:.0f} % | {} | {:.3f} m | {:.3f} m | {:.3f} m | {:.3f} m | {:.2f} m | {} ({}) | {} of {} | {:.1f} % of the time |\n",
                     100 * f.landmark_fraction, f.runs, f.median_1d_m, f.p95_1d_m, f.max_1d_m, f.rmse_m, f.max_error_m,
                     f.localization_failures, f.failures_flagged_lost, f.runs_without_failure, f.runs,
                     f.drive_s > 0 ? 100 * f.lost_while_accurate_s / f.drive_s : 0.0);
  t += "\nA failure: the position error above 0.5 m for 3 s or more (docs/localization.md).\n";
  for (const DriveSummary& d : result.drives)
    if (!d.gps_errors_m.empty())
      t += fmt::format("GPS alone on {} ({:.0f} m, {} fixes): RMSE {:.2f} m, median {:.2f} m, p95 {:.2f} m, max {:.2f} m\n", d.name,
                       d.distance_m, d.gps_errors_m.size(), RootMeanSquare(d.gps_errors_m), Median(d.gps_errors_m),
                       Quantile(d.gps_errors_m, 0.95), *std::max_element(d.gps_errors_m.begin(), d.gps_errors_m.end()));
  return t;
}

ordered_json ScenarioMetrics(const LoadedScenario& scenario, const ScenarioResult& result) {
  ordered_json runs = ordered_json::array();
  for (const ScenarioRun& r : result.runs) {
    ordered_json j = r.metrics;
    j["drive"] = r.drive;
    j["one_d_errors_m"] = r.one_d_errors_m;
    runs.push_back(j);
  }
  ordered_json fractions = ordered_json::array();
  for (const FractionSummary& f : result.by_fraction)
    fractions.push_back({{"landmark_fraction", f.landmark_fraction},
                         {"runs", f.runs},
                         {"reference_landmarks", f.one_d_errors_m.size()},
                         {"median_1d_error_m", Round(f.median_1d_m)},
                         {"p95_1d_error_m", Round(f.p95_1d_m)},
                         {"max_1d_error_m", Round(f.max_1d_m)},
                         {"rmse_m_mean", Round(f.rmse_m)},
                         {"max_error_m", Round(f.max_error_m)},
                         {"lost_events", f.lost_events},
                         {"localization_failures", f.localization_failures},
                         {"failures_flagged_lost", f.failures_flagged_lost},
                         {"lost_while_accurate_s", Round(f.lost_while_accurate_s, 0.1)},
                         {"runs_without_failure", f.runs_without_failure}});
  ordered_json drives = ordered_json::array();
  for (const DriveSummary& d : result.drives) {
    ordered_json j = {{"name", d.name}, {"distance_m", Round(d.distance_m, 0.1)}, {"gps_fixes", d.gps_errors_m.size()}};
    if (!d.gps_errors_m.empty())
      j["gps_alone"] = {{"rmse_m", Round(RootMeanSquare(d.gps_errors_m))}, {"median_m", Round(Median(d.gps_errors_m))},
                        {"p95_m", Round(Quantile(d.gps_errors_m, 0.95))},
                        {"max_m", Round(*std::max_element(d.gps_errors_m.begin(), d.gps_errors_m.end()))}};
    drives.push_back(j);
  }
  return {{"scenario", scenario.spec.name},
          {"file", scenario.file.string()},
          {"world", scenario.world_file.string()},
          {"map", result.map},
          {"drive_m", Round(result.drive_m, 0.1)},
          {"drives", drives},
          {"wall_s", Round(result.wall_s, 0.1)},
          {"by_fraction", fractions},
          {"runs", runs}};
}

}  // namespace sws::scenarios
