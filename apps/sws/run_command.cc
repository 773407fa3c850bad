// `sws run SCENARIO.yaml --out DIR`: a scenario end to end (docs/scenarios.md): the world, the
// map, the chair's drives and every localization run, summarized per landmark fraction in
// DIR/metrics.json, DIR/table.md and a box plot of the 1D errors like the paper's Fig. 16.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <thread>

#include "apps/sws/commands.h"
#include "apps/sws/progress_bar.h"
#include "apps/sws/seed_list.h"
#include "scenarios/scenario_run.h"
#include "sim/plot/box_plot.h"
#include "sim/plot/trajectory_plot.h"
#include "stack/common/statistics.h"
#include "stack/io/output_files.h"

namespace sws::app {

namespace {

struct RunCommandOptions {
  std::string scenario_file;
  std::string out_dir;
  std::string world_seeds;  // "1001-1010" or "1,2,5": replaces the file's
  std::string world_spec;   // replaces the file's
  int jobs = std::max(1u, std::thread::hardware_concurrency());
};

// The targets for the median 1D error, drawn beside the boxes (the paper's Fig. 16
// gives no numbers; its text says sub-decimeter at 50 %).
std::optional<double> TargetMedian1d(double fraction) {
  if (std::abs(fraction - 1.0) < 1e-9) return 0.05;
  if (std::abs(fraction - 0.5) < 1e-9) return 0.08;
  return std::nullopt;
}

// The 1D errors per landmark fraction over every world, like the paper's Fig. 16.
void WriteOneDErrorBoxPlot(const scenarios::LoadedScenario& scenario, const scenarios::ScenarioResult& r,
                           const std::filesystem::path& file) {
  // The y axis spans the boxes and whiskers (as Fig. 16's); outliers beyond it are counted in the label.
  double top = 0.1;
  for (const scenarios::FractionSummary& f : r.by_fraction)
    if (!f.one_d_errors_m.empty()) top = std::max(top, 1.25 * sim::ComputeBoxStats(f.one_d_errors_m).whisker_high);
  std::vector<sim::BoxPlotSeries> series;
  for (const scenarios::FractionSummary& f : r.by_fraction) {
    const auto off = std::count_if(f.one_d_errors_m.begin(), f.one_d_errors_m.end(), [&](double e) { return e > top; });
    const std::string label = fmt::format("{:.0f} %", 100 * f.landmark_fraction);
    series.push_back({off > 0 ? fmt::format("{}, {} above", label, off) : label, f.one_d_errors_m,
                      TargetMedian1d(f.landmark_fraction)});
  }
  sim::BoxPlotStyle style;
  style.y_min = 0.0;
  style.y_max = top;
  style.title = fmt::format("{}: 1D error at the reference landmarks ({})", scenario.spec.name,
                            scenario.world_seeds.size() == 1 ? fmt::format("world seed {}", scenario.world_seeds[0])
                                                             : fmt::format("{} world seeds", scenario.world_seeds.size()));
  style.y_label = "1D error (m)";
  style.reference_label = "target median";
  sim::WriteBoxPlotPng(series, style, file);
}

// Each drive seen from above: the true path, its GPS alone and the first localization of it (Fig. 2).
void WriteDrivePictures(const scenarios::LoadedScenario& scenario, const scenarios::ScenarioResult& r, io::OutputDirectory& out) {
  for (const scenarios::DriveSummary& d : r.drives) {
    const auto run = std::find_if(r.runs.begin(), r.runs.end(), [&](const scenarios::ScenarioRun& x) {
      return x.world_seed == d.world_seed && x.drive == d.name;
    });
    if (d.truth_xy.empty() || run == r.runs.end()) continue;
    std::vector<sim::PlotTrack> tracks;
    tracks.push_back({"true path", d.truth_xy, {35, 35, 35}, false});
    if (!d.gps_xy.empty())
      tracks.push_back({fmt::format("GPS alone (RMSE {:.2f} m)", RootMeanSquare(d.gps_errors_m)), d.gps_xy, {214, 39, 40}, true});
    tracks.push_back({fmt::format("localized, {:.0f} % of the landmarks, seed {} (RMSE {:.2f} m)", 100 * run->landmark_fraction,
                                  run->seed, run->metrics.value("rmse_m", 0.0)),
                      run->estimate_xy, {31, 119, 180}, false});
    sim::TrajectoryPlotStyle plot;
    plot.title = fmt::format("{}: {}, world seed {} ({:.0f} m)", scenario.spec.name, d.name, d.world_seed, d.distance_m);
    sim::WriteTrajectoryPlotPng(tracks, plot, out.StagePath(scenarios::WorldFolder(d.world_seed) + "drives/" + d.name + ".png"));
  }
}

void Run(const RunCommandOptions& o) {
  const scenarios::LoadedScenario scenario =
      scenarios::LoadScenario(o.scenario_file, o.world_seeds.empty() ? std::vector<uint64_t>{} : ParseSeedList(o.world_seeds, "--world-seeds"),
                              o.world_spec);
  io::OutputDirectory out(o.out_dir);  // nothing appears in DIR unless the scenario ran (a world may have failed)
  scenarios::ScenarioResult r;
  {
    std::unique_ptr<ProgressBar> bar;
    std::string stage;
    r = scenarios::RunScenario(scenario, out, o.jobs, [&](const std::string& s, double done, double total) {
      if (s != stage) {
        bar.reset();
        bar = std::make_unique<ProgressBar>(s, s == "localize" ? "runs" : "");
        stage = s;
      }
      bar->Update(done, total);
    });
  }
  const std::string table = scenarios::ScenarioTable(scenario, r);
  if (!r.runs.empty()) {
    WriteOneDErrorBoxPlot(scenario, r, out.StagePath("one_d_error_boxplot.png"));
    WriteDrivePictures(scenario, r, out);
  }
  out.Add("metrics.json", scenarios::ScenarioMetrics(scenario, r).dump(2) + "\n");
  out.Add("table.md", table);
  out.Commit();
  std::printf("%s\n", table.c_str());
  if (r.runs.empty()) {
    std::printf("paper (section 6.1): 186 of 187 poles found, 32 false positives removed by hand, mean error 0.66 m (max 1.15)\n");
  } else {
    std::printf("paper (section 6.2, Fig. 16): sub-decimeter 1D error with 50 %% of the landmarks; 10 loops without a failure\n");
  }
  std::printf("-> %s/ (metrics.json, table.md, one_d_error_boxplot.png; per world world_seed_N/ with map/, drives/ with a picture of each, runs/) in %.0f s\n",
              o.out_dir.c_str(), r.wall_s);
  int failed = 0;
  for (const scenarios::ScenarioWorldResult& w : r.worlds) {
    if (w.error.empty()) continue;
    std::fprintf(stderr, "error: world seed %llu failed: %s\n", static_cast<unsigned long long>(w.world_seed), w.error.c_str());
    ++failed;
  }
  if (failed > 0) {
    std::fprintf(stderr, "error: %d of %zu worlds failed (table.md and metrics.json name them; the others' results are in %s); exit status 1\n",
                 failed, r.worlds.size(), o.out_dir.c_str());
    throw ExitStatus{1};
  }
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* c = app.add_subcommand("run", "Run a scenario: world, map, the chair's drives, localization at each landmark fraction");
  c->add_option("scenario", o->scenario_file, "Scenario YAML (scenarios/*.yaml; docs/scenarios.md)")->required();
  c->add_option("--out", o->out_dir, "Output folder (written when the scenario ran; a world that failed is named there, and the exit status is 1)")->required();
  c->add_option("--world", o->world_spec, "World spec to run in, replacing the file's world.spec: a shipped world's name or a YAML file");
  c->add_option("--world-seeds", o->world_seeds,
                "World seeds to run in, replacing the file's world.seeds: a list (1,2,5) or a range (1001-1010)");
  c->add_option("--jobs", o->jobs, "Worlds prepared, then localization runs, at a time")->check(CLI::Range(1, 64))->capture_default_str();
  c->callback([o] { Run(*o); });
}

}  // namespace sws::app
