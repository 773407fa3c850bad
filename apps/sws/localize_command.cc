// `sws localize`: the chair's localization (paper section 5) on a recorded chair log against a
// landmark map, scored against the log's ground truth (docs/localization.md).
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "apps/sws/commands.h"
#include "apps/sws/progress_bar.h"
#include "scenarios/localization_score.h"
#include "scenarios/localize_run.h"
#include "stack/common/config.h"
#include "stack/io/output_files.h"

namespace sws::app {

namespace {

struct LocalizeCommandOptions {
  scenarios::LocalizeOptions run;
  std::string config_file, sensor_file, estimator, association;
  std::string out_dir;
};

void Run(LocalizeCommandOptions& o) {
  if (!o.config_file.empty()) o.run.config = LoadConfigFile<scenarios::LocalizeConfig>(o.config_file);
  if (!o.sensor_file.empty()) o.run.robot = LoadConfigFile<localization::RangeBearingRobot>(o.sensor_file);
  if (!o.estimator.empty()) o.run.config.estimator = o.estimator;
  if (!o.association.empty()) o.run.config.association = o.association;
  io::OutputDirectory out(o.out_dir);  // nothing appears in DIR unless every file is written
  scenarios::LocalizeResult r;
  {
    ProgressBar bar("localize", "s");
    r = scenarios::LocalizeRun(o.run, [&](double done, double total) { bar.Update(done, total); });
  }
  nlohmann::ordered_json metrics = r.metrics;
  metrics["log"] = o.run.log_file.string();
  metrics["map"] = o.run.map_dir.string();
  metrics["config"] = JsonArchive::ToJson(o.run.config);
  out.Add("trajectory.tum", scenarios::TrajectoryTum(r.trajectory));
  out.Add("health.csv", scenarios::HealthCsv(r.trajectory));
  out.Add("landmarks_used.csv", scenarios::LandmarksCsv(r.used_landmarks));
  if (!r.true_pose.empty()) out.Add("errors.csv", scenarios::ErrorsCsv(r.trajectory, r.true_pose));
  out.Add("metrics.json", metrics.dump(2) + "\n");
  out.Commit();
  const auto& m = r.metrics;
  std::printf("localize %s on %s (%zu of %d landmarks) -> %s/\n", o.run.log_file.c_str(),
              o.run.map_dir.empty() ? "its landmarks" : o.run.map_dir.c_str(), r.used_landmarks.size(), r.map_landmarks, o.out_dir.c_str());
  if (!r.association.empty())
    std::printf("  %s, association by %s, sensor and odometry: %s\n", o.run.config.estimator == "ekf" ? "EKF (known ids)" : "particle filter",
                r.association.c_str(), r.robot.value("source", "?").c_str());
  if (m.contains("rmse_m")) {
    std::printf("  %d updates; position error RMSE %.3f m, median %.3f m, max %.3f m; heading RMSE %.4f rad\n", r.sweeps,
                m["rmse_m"].get<double>(), m["median_error_m"].get<double>(), m["max_error_m"].get<double>(),
                m["heading_rmse_rad"].get<double>());
    std::printf("  1D error at %d reference landmarks: median %.3f m, p95 %.3f m (paper, Fig. 16: sub-decimeter)\n",
                m["reference_landmarks"].get<int>(), m["median_1d_error_m"].get<double>(), m["p95_1d_error_m"].get<double>());
    std::printf("  lost events %d, localization failures %d; update %.3f ms mean, %.3f ms p99\n", m["lost_events"].get<int>(),
                m["localization_failures"].get<int>(), m["update_ms_mean"].get<double>(), m["update_ms_p99"].get<double>());
  } else {
    std::printf("  %d updates (no ground truth to score against); update %.3f ms mean, %.3f ms p99\n", r.sweeps,
                m["update_ms_mean"].get<double>(), m["update_ms_p99"].get<double>());
  }
  std::printf("%s\n", r.metrics.dump().c_str());
}

}  // namespace

void AddLocalizeCommand(CLI::App& app) {
  auto o = std::make_shared<LocalizeCommandOptions>();
  CLI::App* c = app.add_subcommand("localize", "Localize a recorded chair run on a landmark map (particle filter, section 5.4)");
  c->add_option("log", o->run.log_file,
                "Chair log (.swslog) from `sws sim record --robot wheelchair`, or a log from `sws import range-bearing`")
      ->required();
  c->add_option("--map", o->run.map_dir,
                "Map folder with landmarks.geojson: `sws map build`'s output, or a world's (ground truth); a range-bearing "
                "log's own landmarks when absent");
  c->add_option("--landmark-fraction", o->run.landmark_fraction, "Keep this share of the map's landmarks, chosen by the seed")
      ->capture_default_str();
  c->add_option("--seed", o->run.seed, "Seed of the particle filter and the landmark choice")->capture_default_str();
  c->add_option("--config", o->config_file, "Localization parameters YAML (LocalizeConfig; defaults otherwise)");
  c->add_option("--sensor", o->sensor_file,
                "Range-bearing log: sensor and odometry description YAML (`sws calibrate`'s output) instead of the log's own");
  c->add_option("--estimator", o->estimator, "Range-bearing log: particle_filter (default) or ekf (the textbook EKF, known ids)")
      ->check(CLI::IsMember({"particle_filter", "ekf"}));
  c->add_option("--association", o->association, "Range-bearing log: auto (ids when the log has them), ids or geometry")
      ->check(CLI::IsMember({"auto", "ids", "geometry"}));
  c->add_option("--out", o->out_dir, "Output folder: trajectory.tum, health.csv, landmarks_used.csv (the dropout subset), metrics.json, and errors.csv against the ground truth when the log has one (written only when complete)")->required();
  c->callback([o] { Run(*o); });
}

}  // namespace sws::app
