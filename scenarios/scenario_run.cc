#include "scenarios/scenario_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>

#include "scenarios/false_landmarks.h"
#include "scenarios/localization_score.h"
#include "scenarios/record_run.h"
#include "stack/common/error.h"
#include "stack/common/parallel_for.h"
#include "stack/common/rounding.h"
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
  drive->truth_xy = mapping::TruePath(truth);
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

// A pole this close to the trike's true path is one its side lidars could map (5 m from the
// lidar, plus its mount).
constexpr double kPolesReachM = 5.5;

// What one world of a scenario gives the localization runs: its map and its drives.
struct PreparedWorld {
  uint64_t world_seed = 0;
  worlds::WorldSpec spec;  // with the world seed
  mapping::LandmarkMap map;
  nlohmann::ordered_json map_json;
  std::vector<std::pair<std::string, std::filesystem::path>> drives;  // name, log
  std::vector<DriveSummary> drive_summaries;
  std::string error;  // the world failed (a drive that never finished, a map that could not be built)
  bool kept_unfinished = false;  // and a drive's log up to where it stopped is staged
};

// A drive that did not finish, its log kept as the output's name.unfinished.swslog.
struct DriveNotFinished : InputError {
  using InputError::InputError;
};

// RecordRun into `out`'s file `name` (options.out is set to its staged path). A drive that does
// not finish keeps what it recorded in the output (name.unfinished.swslog, named so in the error):
// DriveNotFinished.
RecordResult RecordKeepingUnfinished(RecordOptions& options, io::OutputDirectory& out, const std::string& name,
                                     const std::function<void(double, double)>& progress) {
  options.out = out.StagePath(name);
  try {
    return RecordRun(options, progress);
  } catch (const InputError& e) {
    out.Discard(name);
    const std::filesystem::path staged = UnfinishedLogPath(options.out);
    if (!std::filesystem::exists(staged)) throw;
    const std::string kept = UnfinishedLogPath(name).string();
    out.StagePath(kept);
    std::string what = e.what();
    if (const size_t at = what.find(staged.string()); at != std::string::npos) what.replace(at, staged.string().size(), kept);
    throw DriveNotFinished(what);
  }
}

// One world: its files, the map, the false landmarks and the chair's drives, staged under
// WorldFolder(world_seed). `progress(units done)` counts 1 per recording or map build.
PreparedWorld PrepareWorld(const LoadedScenario& scenario, uint64_t world_seed, io::OutputDirectory& out,
                           const std::function<void(const std::string&, double)>& progress) {
  const ScenarioSpec& s = scenario.spec;
  const std::string dir = WorldFolder(world_seed);
  PreparedWorld p;
  p.world_seed = world_seed;
  const worlds::World world = worlds::GenerateWorld(worlds::LoadWorldSpec(scenario.world_file), world_seed);
  p.spec = world.spec;
  const MapFrame frame(p.spec.origin);
  out.Add(dir + "world/landmarks.geojson", worlds::LandmarksGeoJson(world).dump(1) + "\n");
  out.Add(dir + "world/route.geojson", worlds::RouteGeoJson(world).dump(1) + "\n");
  out.Add(dir + "world/distractors.geojson", worlds::DistractorsGeoJson(world).dump(1) + "\n");  // for `sws map eval`'s causes
  out.Add(dir + "world/world.json", worlds::WorldSummary(world).dump(2) + "\n");
  double units = 0;

  // The map.
  if (s.map.source == "ground_truth") {
    p.map = TruthMap(world);
    p.map_json = {{"source", "ground_truth"}, {"landmarks", p.map.size()}};
  } else {
    RecordOptions trike;
    trike.world_file = scenario.world_file;
    trike.world_spec = p.spec;
    trike.robot = "trike";
    trike.seed = s.map.trike_seed;
    trike.overlap_m = s.map.trike_overlap_m;
    RecordKeepingUnfinished(trike, out, dir + "trike.swslog",
                            [&](double done, double total) { progress("record trike lap", units + done / std::max(total, 1e-9)); });
    progress("build map", ++units);
    const std::filesystem::path anchors_file = out.StagePath(dir + "world/anchors.yaml");
    io::WriteFileAtomically(anchors_file, worlds::AnchorsYaml(world));
    const io::LogReader log(trike.out);
    const mapping::MapBuildResult built = mapping::BuildMap(log, mapping::MapBuildConfig{}, mapping::LoadAnchors(anchors_file, frame).anchors,
                                                            [&](const std::string&, double f) { progress("build map", units + f); });
    progress("build map", ++units);
    const mapping::MapIdentity identity{p.spec.name, world_seed};
    out.Add(dir + "map/landmarks_v1.geojson", mapping::LandmarkMapGeoJson(frame, built.v1, "landmark_map_v1", identity).dump(1) + "\n");
    const io::Json v2 = mapping::LandmarkMapGeoJson(frame, built.v2, "landmark_map_v2", identity);
    out.Add(dir + "map/landmarks.geojson", v2.dump(1) + "\n");
    // The drives are localized on the map as its file holds it (rounded), so that `sws localize`
    // on a drive and this folder gives the run's numbers to the last digit.
    p.map = mapping::ParseLandmarkMapGeoJson(v2, dir + "map/landmarks.geojson").landmarks;
    out.Add(dir + "map/route.geojson", mapping::RouteGeoJson(frame, built.route).dump(1) + "\n");
    // Scored on the poles the lap passed (in range of the side lidars): all of a loop world's,
    // part of a city's.
    const mapping::LandmarkScore score =
        mapping::ScoreLandmarks(built.v2, mapping::PolesAlong(TruthOf(world), mapping::TruePath(log), kPolesReachM));
    p.map_json = {{"source", "pipeline"}, {"trike_seed", s.map.trike_seed}, {"landmarks", p.map.size()},
                  {"score_v2", mapping::ToJson(score)}, {"quality", built.quality.ToJson()}};
  }
  if (s.localization.false_landmark_fraction > 0) {
    const size_t before = p.map.size();
    const io::Json with_false = mapping::LandmarkMapGeoJson(
        frame, WithFalseLandmarks(p.map, world, s.localization.false_landmark_fraction, s.map.trike_seed), "landmark_map_v2",
        {p.spec.name, world_seed});
    out.Add(dir + "map/landmarks_with_false.geojson", with_false.dump(1) + "\n");
    p.map = mapping::ParseLandmarkMapGeoJson(with_false, dir + "map/landmarks_with_false.geojson").landmarks;
    p.map_json["false_landmarks"] = p.map.size() - before;
  }

  // The chair's drives, in the world as changed since the map was made.
  worlds::WorldSpec drive_world = p.spec;
  if (s.drive.world_changes.Any()) {
    drive_world = s.drive.world_changes.AppliedTo(p.spec);
    worlds::World changed;
    try {
      changed = worlds::GenerateWorld(drive_world, world_seed);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: drive.world_changes: {}", scenario.file.string(), e.what()));
    }
    out.Add(dir + "world_driven/landmarks.geojson", worlds::LandmarksGeoJson(changed).dump(1) + "\n");
    out.Add(dir + "world_driven/world.json", worlds::WorldSummary(changed).dump(2) + "\n");
  }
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
    const std::string stage = fmt::format("record {} ({}/{})", name, i + 1, s.drive.directions.size());
    const RecordResult r = RecordKeepingUnfinished(chair, out, dir + "drives/" + name + ".swslog",
                                                   [&](double done, double total) { progress(stage, units + done / std::max(total, 1e-9)); });
    progress(stage, ++units);
    p.drives.push_back({name, chair.out});
    p.drive_summaries.push_back({world_seed, name, r.distance_m, {}, {}, {}});
    ScoreGpsAlone(chair.out, frame, &p.drive_summaries.back());
  }
  return p;
}

// Recordings and map builds of one world, the units PrepareWorld reports.
double PrepareUnits(const ScenarioSpec& s) {
  return (s.map.source == "pipeline" ? 2.0 : 0.0) + static_cast<double>(s.drive.directions.size());
}

// The runs of one fraction (and one world, when `world_seed` is set), summarized.
FractionSummary Summarize(const std::vector<ScenarioRun>& runs, double fraction, std::optional<uint64_t> world_seed) {
  FractionSummary sum;
  sum.world_seed = world_seed;
  sum.landmark_fraction = fraction;
  for (const ScenarioRun& run : runs) {
    if (run.landmark_fraction != fraction || (world_seed && run.world_seed != *world_seed)) continue;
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
  return sum;
}

// "lehigh_loop, world seed 3" or "lehigh_loop, 10 world seeds (1001-1010)".
std::string WorldsName(const LoadedScenario& scenario) {
  const std::vector<uint64_t>& seeds = scenario.world_seeds;
  const std::string name = scenario.world_file.stem().string();
  if (seeds.size() == 1) return fmt::format("{}, world seed {}", name, seeds[0]);
  bool consecutive = true;
  for (size_t i = 1; i < seeds.size(); ++i) consecutive = consecutive && seeds[i] == seeds[i - 1] + 1;
  std::string list;
  if (consecutive) {
    list = fmt::format("{}-{}", seeds.front(), seeds.back());
  } else {
    for (uint64_t w : seeds) list += (list.empty() ? "" : ", ") + std::to_string(w);
  }
  return fmt::format("{}, {} world seeds ({})", name, seeds.size(), list);
}

// The maps: a row per world with its score (the pipeline's) or its counts.
std::string MapTable(const std::vector<ScenarioWorldResult>& worlds) {
  std::string t = "\n| world seed | map | landmarks | recall | precision | false positives | mean error | max error | self-check |\n";
  t += "|---|---|---|---|---|---|---|---|---|\n";
  for (const ScenarioWorldResult& w : worlds) {
    if (!w.error.empty()) {
      t += fmt::format("| {} | FAILED: {} | | | | | | | |\n", w.world_seed, w.error);
      continue;
    }
    const int false_landmarks = w.map.value("false_landmarks", 0);
    t += fmt::format("| {} | {} | {}{} |", w.world_seed, w.map["source"].get<std::string>(), w.map["landmarks"].get<int>(),
                     false_landmarks > 0 ? fmt::format(" + {} false", false_landmarks) : "");
    if (w.map.contains("score_v2")) {
      const auto& v = w.map["score_v2"];
      const auto& q = w.map["quality"];
      // Recall with its counts: 188 of 190 (0.9895) misses a 0.99 target that "0.990" seems to meet.
      t += fmt::format(" {:.3f} ({} of {}) | {:.3f} | {} | {:.3f} m | {:.3f} m | {} |\n", v["recall"].get<double>(),
                       v["matched"].get<int>(), v["truth_count"].get<int>(), v["precision"].get<double>(),
                       v["false_positives"].get<int>(), v["mean_error_m"].get<double>(), v["max_error_m"].get<double>(),
                       !q.value("assessed", false) ? "not assessed" : q.value("trusted", false) ? "trusted" : "NOT TRUSTED");
    } else {
      t += " | | | | | |\n";
    }
  }
  return t;
}

}  // namespace

std::string WorldFolder(uint64_t world_seed) { return fmt::format("world_seed_{}/", world_seed); }

namespace {

using Report = std::function<void(const std::string& stage, double done, double total)>;

// Every world, `jobs` at a time: its map and its drives. One world shows its stages; several
// show one bar over all their recordings and map builds.
std::vector<PreparedWorld> PrepareWorlds(const LoadedScenario& scenario, io::OutputDirectory& out, int jobs, const Report& report) {
  const ScenarioSpec& s = scenario.spec;
  std::mutex mutex;
  const size_t world_count = scenario.world_seeds.size();
  std::vector<PreparedWorld> prepared(world_count);
  std::vector<double> units_done(world_count, 0.0);
  const double units_total = PrepareUnits(s) * static_cast<double>(world_count);
  const auto progress = [&](size_t w) {
    return [&, w](const std::string& stage, double units) {
      const std::lock_guard lock(mutex);
      units_done[w] = units;
      double sum = 0;
      for (double u : units_done) sum += u;
      if (world_count == 1) {
        report(stage, units, PrepareUnits(s));
      } else {
        report(fmt::format("record and map {} worlds", world_count), sum, units_total);
      }
    };
  };
  // A world that fails is reported and the others go on: one trike lap that never ends should
  // not cost a batch its other worlds.
  RunInParallel(world_count, jobs, [&](size_t w) {
    const auto failed = [&](const std::exception& e, bool kept) {
      prepared[w] = {};
      prepared[w].world_seed = scenario.world_seeds[w];
      prepared[w].error = e.what();
      prepared[w].kept_unfinished = kept;
    };
    try {
      prepared[w] = PrepareWorld(scenario, scenario.world_seeds[w], out, progress(w));
    } catch (const DriveNotFinished& e) {
      failed(e, true);
    } catch (const std::exception& e) {
      failed(e, false);
    }
  });
  // With every world failed, the output is written only for a drive's log to look at.
  const auto nothing_to_show = [](const PreparedWorld& p) { return !p.error.empty() && !p.kept_unfinished; };
  if (std::all_of(prepared.begin(), prepared.end(), nothing_to_show))
    throw InputError(world_count == 1 ? prepared[0].error : fmt::format("every world failed; the first: {}", prepared[0].error));
  return prepared;
}

// Every drive of the prepared worlds at every fraction and seed, `jobs` at a time: the runs in
// a fixed order into `result` (which has none yet), their trajectory, health and errors files
// into `out`.
void LocalizeDrives(const LoadedScenario& scenario, const std::vector<PreparedWorld>& prepared, io::OutputDirectory& out,
                    int jobs, const Report& report, ScenarioResult& result) {
  SWS_CHECK(result.runs.empty(), "LocalizeDrives fills the runs of a result that has none");
  const ScenarioSpec& s = scenario.spec;
  struct RunInput {
    const PreparedWorld* world;
    std::filesystem::path log;
  };
  std::vector<RunInput> inputs;
  for (const PreparedWorld& p : prepared)
    for (const auto& [name, file] : p.drives)
      for (double f : s.localization.landmark_fractions)
        for (uint64_t seed : s.localization.seeds) {
          result.runs.push_back({p.world_seed, name, f, seed, {}, {}, {}});
          inputs.push_back({&p, file});
        }
  const size_t count = inputs.size();
  std::vector<std::string> tums(count), healths(count), errors(count), used(count);
  std::atomic<size_t> done{0};
  RunInParallel(count, jobs, [&](size_t k) {
    ScenarioRun& run = result.runs[k];
    LocalizeOptions o;
    o.log_file = inputs[k].log;
    o.map_dir = scenario.file;  // named in messages
    o.map = mapping::LandmarkMapFile{inputs[k].world->spec.origin, inputs[k].world->map,
                                     mapping::MapIdentity{inputs[k].world->spec.name, inputs[k].world->world_seed}};
    o.landmark_fraction = run.landmark_fraction;
    o.seed = run.seed;
    o.config = s.localization.config;
    const LocalizeResult r = LocalizeRun(o);
    run.metrics = r.metrics;
    run.one_d_errors_m = r.one_d_errors_m;
    for (const LocalizedPose& p : r.trajectory) run.estimate_xy.push_back(p.map_from_base.translation());
    tums[k] = TrajectoryTum(r.trajectory);
    healths[k] = HealthCsv(r.trajectory);
    errors[k] = ErrorsCsv(r.trajectory, r.true_pose);
    used[k] = LandmarksCsv(r.used_landmarks);
    report("localize", static_cast<double>(++done), static_cast<double>(count));
  });
  for (size_t k = 0; k < count; ++k) {
    const ScenarioRun& run = result.runs[k];
    const std::string dir =
        fmt::format("{}runs/{}_{}_s{}/", WorldFolder(run.world_seed), run.drive, FractionName(run.landmark_fraction), run.seed);
    out.Add(dir + "trajectory.tum", tums[k]);
    out.Add(dir + "health.csv", healths[k]);
    out.Add(dir + "errors.csv", errors[k]);
    out.Add(dir + "landmarks_used.csv", used[k]);
  }
}

}  // namespace

ScenarioResult RunScenario(const LoadedScenario& scenario, io::OutputDirectory& out, int jobs,
                           const ScenarioProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Report report = [&](const std::string& stage, double done, double total) {
    if (progress) progress(stage, done, total);
  };
  ScenarioResult result;
  const std::vector<PreparedWorld> prepared = PrepareWorlds(scenario, out, jobs, report);
  for (const PreparedWorld& p : prepared) {
    result.worlds.push_back({p.world_seed, p.map_json, p.error});
    for (const DriveSummary& d : p.drive_summaries) {
      result.drive_m += d.distance_m;
      result.drives.push_back(d);
    }
  }
  LocalizeDrives(scenario, prepared, out, jobs, report, result);
  // Per world and fraction, and per fraction over the worlds, pooled over drives and seeds.
  const ScenarioSpec& s = scenario.spec;
  for (const ScenarioWorldResult& w : result.worlds)
    for (double f : s.localization.landmark_fractions)
      if (w.error.empty()) result.by_world_fraction.push_back(Summarize(result.runs, f, w.world_seed));
  for (double f : s.localization.landmark_fractions) result.by_fraction.push_back(Summarize(result.runs, f, std::nullopt));
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

std::string ScenarioTable(const LoadedScenario& scenario, const ScenarioResult& result) {
  const ScenarioSpec& s = scenario.spec;
  std::string t = fmt::format("scenario {}: {}; {} drive(s) per world, {:.0f} m in all\n", s.name, WorldsName(scenario),
                              s.drive.directions.size(), result.drive_m);
  t += MapTable(result.worlds);
  const auto table = [](const std::vector<FractionSummary>& rows, bool per_world) {
    std::string out = per_world ? "| world seed " : "";
    out += "| landmarks | runs | 1D median | 1D p95 | 1D max | RMSE (mean) | max error | failures (lost flag up) | runs without failure | lost on an accurate pose |\n";
    out += per_world ? "|---" : "";
    out += "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const FractionSummary& f : rows) {
      if (per_world) out += fmt::format("| {} ", *f.world_seed);
      out += fmt::format("| {:.0f} % | {} | {:.3f} m | {:.3f} m | {:.3f} m | {:.3f} m | {:.2f} m | {} ({}) | {} of {} | {:.1f} % of the time |\n",
                         100 * f.landmark_fraction, f.runs, f.median_1d_m, f.p95_1d_m, f.max_1d_m, f.rmse_m, f.max_error_m,
                         f.localization_failures, f.failures_flagged_lost, f.runs_without_failure, f.runs,
                         f.drive_s > 0 ? 100 * f.lost_while_accurate_s / f.drive_s : 0.0);
    }
    return out;
  };
  if (result.runs.empty()) return t;  // the map alone
  if (result.worlds.size() > 1) t += "\nPer world:\n\n" + table(result.by_world_fraction, true);
  t += fmt::format("\n{}:\n\n", result.worlds.size() > 1 ? "Over every world" : "The runs");
  t += table(result.by_fraction, false);
  t += "\nA failure: the position error above 0.5 m for 3 s or more (docs/localization.md).\n";
  for (const DriveSummary& d : result.drives)
    if (!d.gps_errors_m.empty())
      t += fmt::format("GPS alone on {} in world seed {} ({:.0f} m, {} fixes): RMSE {:.2f} m, median {:.2f} m, p95 {:.2f} m, max {:.2f} m\n",
                       d.name, d.world_seed, d.distance_m, d.gps_errors_m.size(), RootMeanSquare(d.gps_errors_m),
                       Median(d.gps_errors_m), Quantile(d.gps_errors_m, 0.95),
                       *std::max_element(d.gps_errors_m.begin(), d.gps_errors_m.end()));
  return t;
}

namespace {

ordered_json ToJson(const FractionSummary& f) {
  ordered_json j = ordered_json::object();
  if (f.world_seed) j["world_seed"] = *f.world_seed;
  j["landmark_fraction"] = f.landmark_fraction;
  j["runs"] = f.runs;
  j["reference_landmarks"] = f.one_d_errors_m.size();
  j["median_1d_error_m"] = RoundTo(f.median_1d_m, 1e-4);
  j["p95_1d_error_m"] = RoundTo(f.p95_1d_m, 1e-4);
  j["max_1d_error_m"] = RoundTo(f.max_1d_m, 1e-4);
  j["rmse_m_mean"] = RoundTo(f.rmse_m, 1e-4);
  j["max_error_m"] = RoundTo(f.max_error_m, 1e-4);
  j["lost_events"] = f.lost_events;
  j["localization_failures"] = f.localization_failures;
  j["failures_flagged_lost"] = f.failures_flagged_lost;
  j["lost_while_accurate_s"] = RoundTo(f.lost_while_accurate_s, 0.1);
  j["runs_without_failure"] = f.runs_without_failure;
  return j;
}

}  // namespace

ordered_json ScenarioMetrics(const LoadedScenario& scenario, const ScenarioResult& result) {
  ordered_json runs = ordered_json::array();
  for (const ScenarioRun& r : result.runs) {
    ordered_json j = r.metrics;
    j["drive"] = r.drive;
    j["one_d_errors_m"] = r.one_d_errors_m;
    runs.push_back(j);
  }
  ordered_json worlds = ordered_json::array();
  for (const ScenarioWorldResult& w : result.worlds)
    worlds.push_back(w.error.empty() ? ordered_json{{"world_seed", w.world_seed}, {"map", w.map}}
                                     : ordered_json{{"world_seed", w.world_seed}, {"error", w.error}});
  ordered_json per_world = ordered_json::array(), fractions = ordered_json::array();
  for (const FractionSummary& f : result.by_world_fraction) per_world.push_back(ToJson(f));
  for (const FractionSummary& f : result.by_fraction) fractions.push_back(ToJson(f));
  ordered_json drives = ordered_json::array();
  for (const DriveSummary& d : result.drives) {
    ordered_json j = {{"world_seed", d.world_seed}, {"name", d.name}, {"distance_m", RoundTo(d.distance_m, 0.1)},
                      {"gps_fixes", d.gps_errors_m.size()}};
    if (!d.gps_errors_m.empty())
      j["gps_alone"] = {{"rmse_m", RoundTo(RootMeanSquare(d.gps_errors_m), 1e-4)},
                        {"median_m", RoundTo(Median(d.gps_errors_m), 1e-4)},
                        {"p95_m", RoundTo(Quantile(d.gps_errors_m, 0.95), 1e-4)},
                        {"max_m", RoundTo(*std::max_element(d.gps_errors_m.begin(), d.gps_errors_m.end()), 1e-4)}};
    drives.push_back(j);
  }
  return {{"scenario", scenario.spec.name},
          {"file", scenario.file.string()},
          {"world", scenario.world_file.string()},
          {"world_seeds", scenario.world_seeds},
          {"worlds", worlds},
          {"drive_m", RoundTo(result.drive_m, 0.1)},
          {"drives", drives},
          {"wall_s", RoundTo(result.wall_s, 0.1)},
          {"by_world_fraction", per_world},
          {"by_fraction", fractions},
          {"runs", runs}};
}

}  // namespace sws::scenarios
