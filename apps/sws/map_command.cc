// `sws map build` and `sws map eval`: the mapping pipeline of paper section 4 on a trike log, and
// its score against a generated world's ground truth (docs/map-files.md).
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "apps/sws/commands.h"
#include "apps/sws/progress_bar.h"
#include "scenarios/map_ground_truth.h"
#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/io/output_files.h"
#include "stack/io/tum_trajectory.h"
#include "stack/mapping/anchors_file.h"
#include "stack/mapping/annotations_file.h"
#include "stack/mapping/map_builder.h"
#include "stack/mapping/map_evaluation.h"
#include "stack/mapping/map_files.h"
#include "stack/mapping/route_evaluation.h"
#include "stack/mapping/route_files.h"
#include "stack/common/rounding.h"

namespace sws::app {

namespace {

struct BuildOptions {
  std::string log_file;
  std::string out_dir;
  std::string anchors_file;
  int anchor_count = -1;
  std::string annotations_file;
  std::string config_file;
  bool trace = false;
};


// Per tagged anchor: its name, the landmark it tags, its map position and the v2 landmark's
// distance from it (m), so a wrong tag or a bad click shows.
io::Json TaggedAnchorsJson(const mapping::MapBuildResult& r) {
  io::Json out = io::Json::array();
  for (const mapping::Anchor& a : r.tagged_anchors) {
    io::Json j = {{"name", a.name}, {"landmark_id", a.landmark_id}, {"x_m", RoundTo(a.position_m.x(), 1e-3)},
                  {"y_m", RoundTo(a.position_m.y(), 1e-3)}};
    for (const mapping::Landmark& l : r.v2)
      if (l.id == a.landmark_id) j["v2_distance_m"] = RoundTo((l.position_m - a.position_m).norm(), 1e-3);
    out.push_back(j);
  }
  return out;
}

// The pose track, every 10th sample, and the refined trajectory at most 4 times a second, as TUM
// trajectories.
std::string TumTrajectory(const mapping::PoseTrack& track) {
  std::vector<io::StampedPose> poses;
  for (size_t i = 0; i < track.size(); i += 10) poses.push_back({track.samples()[i].stamp, track.samples()[i].MapFromBase()});
  return io::TumTrajectory(poses, "map_from_base, sws map build");
}
std::string TumTrajectory(const std::vector<mapping::RefinedPose>& trajectory, const std::string& refinement) {
  std::vector<io::StampedPose> poses;
  for (const mapping::RefinedPose& p : trajectory)
    if (poses.empty() || (p.stamp - poses.back().stamp).seconds() >= 0.249) poses.push_back(io::Planar(p.stamp, p.map_from_base));
  return io::TumTrajectory(poses, "refined map_from_base, planar, " + refinement + ", <= 4 Hz");
}

void RunBuild(const BuildOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const mapping::MapBuildConfig config =
      o.config_file.empty() ? mapping::MapBuildConfig{} : LoadConfigFile<mapping::MapBuildConfig>(o.config_file);
  io::LogReader log(o.log_file);
  const MapFrame frame(mapping::ReadTrikeGeometry(log).origin);  // checks the log before any work
  const mapping::MapIdentity identity = mapping::WorldOfLog(log);
  std::vector<mapping::Anchor> anchors;
  if (!o.anchors_file.empty()) {
    mapping::AnchorsFile file = mapping::LoadAnchors(o.anchors_file, frame);
    mapping::CheckSameWorld(file.identity, o.anchors_file, identity, o.log_file);
    anchors = std::move(file.anchors);
  }
  if (o.anchor_count >= 0) anchors = mapping::SpreadAnchors(anchors, o.anchor_count);
  mapping::RouteAnnotations annotations;
  if (!o.annotations_file.empty()) annotations = mapping::LoadRouteAnnotations(o.annotations_file, frame);
  io::OutputDirectory out(o.out_dir);  // nothing appears in DIR unless every file is written
  mapping::MapBuildResult r;
  std::vector<mapping::ClusterTrace> trace;
  {
    ProgressBar bar("map build", "%");
    std::optional<mapping::PoseTrack> truth_track;
    if (config.pose_source == "ground_truth") truth_track = scenarios::GroundTruthPoseTrack(log);
    r = mapping::BuildMap(log, config, anchors, [&](const std::string&, double f) { bar.Update(100 * f, 100); },
                          o.trace ? &trace : nullptr, annotations, truth_track ? &*truth_track : nullptr);
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const scenarios::MapPoseErrors pose_errors = scenarios::ScoreMapPoses(log, r);  // against ground truth, when the log has it

  io::Json stages = io::Json::object();
  for (const auto& [k, v] : r.stage_s) stages[k] = RoundTo(v, 1e-3);
  const mapping::SegmentationStats& s = r.segmentation;
  io::Json segmentation = s.ToJson();
  segmentation["candidates"] = r.candidates.size();
  segmentation["stage_s"] = {{"register", RoundTo(s.register_s, 1e-3)},
                             {"ground", RoundTo(s.ground_s, 1e-3)},
                             {"cluster", RoundTo(s.cluster_s, 1e-3)},
                             {"gates", RoundTo(s.gates_s, 1e-3)}};
  io::Json summary = {{"log", o.log_file},
                      {"world", identity.world},
                      {"world_seed", identity.world_seed ? io::Json(*identity.world_seed) : io::Json(nullptr)},
                      {"log_duration_s", RoundTo(r.log_duration_s, 1e-3)},
                      {"trajectory_length_m", RoundTo(r.poses.track.LengthM(), 1e-2)},
                      {"gps_updates", r.poses.gps_updates},
                      {"attitude_updates", r.poses.attitude_updates},
                      {"pose_rmse_m", RoundTo(pose_errors.rmse_m, 1e-4)},
                      {"pose_max_error_m", RoundTo(pose_errors.max_m, 1e-4)},
                      {"anchor_fixes", r.anchor_fixes},
                      {"fence_rejected", r.fence_rejected},
                      {"anchored_pose_rmse_m", RoundTo(pose_errors.anchored_rmse_m, 1e-4)},
                      {"anchored_pose_max_error_m", RoundTo(pose_errors.anchored_max_m, 1e-4)},
                      {"refined_pose_rmse_m", RoundTo(pose_errors.refined_rmse_m, 1e-4)},
                      {"refined_pose_max_error_m", RoundTo(pose_errors.refined_max_m, 1e-4)},
                      {"landmarks_v1", r.v1.size()},
                      {"landmarks_v2", r.v2.size()},
                      {"refinement", r.refinement},
                      {"anchors", anchors.size()},
                      {"tagged_anchors", TaggedAnchorsJson(r)},
                      {"refinement_stats", r.refined.StatsJson()},
                      {"smoothing_stats", r.smoothing.ToJson()},
                      {"segmentation", segmentation},
                      {"stage_s", stages},
                      {"wall_s", RoundTo(wall_s, 1e-3)},
                      {"speed_vs_real_time", RoundTo(r.log_duration_s / std::max(wall_s, 1e-9), 1e-2)},
                      {"config", JsonArchive::ToJson(config)}};
  summary["quality"] = r.quality.ToJson();
  summary["route"] = mapping::RouteSummaryJson(r.route);
  summary["route"]["annotations"] = o.annotations_file;
  out.Add("landmarks_v1.geojson", mapping::LandmarkMapGeoJson(frame, r.v1, "landmark_map_v1", identity).dump(1) + "\n");
  out.Add("landmarks.geojson", mapping::LandmarkMapGeoJson(frame, r.v2, "landmark_map_v2", identity).dump(1) + "\n");
  out.Add("route.geojson", mapping::RouteGeoJson(frame, r.route).dump(1) + "\n");
  out.Add("map.json", summary.dump(2) + "\n");
  out.Add("trajectory.tum", TumTrajectory(r.poses.track));
  out.Add("trajectory_refined.tum", TumTrajectory(r.refined.trajectory, r.refinement));
  if (o.trace) {
    io::Json features = io::Json::array();
    for (const mapping::ClusterTrace& c : trace)
      features.push_back(io::GeoJsonPoint(frame, c.centroid_m.head<2>(),
                                          {{"verdict", c.verdict}, {"gates", c.gates}, {"sensor", c.sensor}, {"window", c.window},
                                           {"x_m", RoundTo(c.centroid_m.x(), 1e-4)}, {"y_m", RoundTo(c.centroid_m.y(), 1e-4)},
                                           {"points", c.shape.points}, {"height_m", RoundTo(c.shape.height_m, 1e-3)},
                                           {"width_m", RoundTo(c.shape.width_m, 1e-3)}, {"depth_m", RoundTo(c.shape.depth_m, 1e-3)},
                                           {"axis_tilt_rad", RoundTo(c.shape.axis_tilt_rad, 1e-3)},
                                           {"lambda", {c.shape.eigenvalues(0), c.shape.eigenvalues(1), c.shape.eigenvalues(2)}},
                                           {"leg_band_width_m", RoundTo(c.shape.leg_band_width_m, 1e-3)},
                                           {"torso_band_width_m", RoundTo(c.shape.torso_band_width_m, 1e-3)}}));
    io::Json rear = io::Json::array();
    for (const Eigen::Vector2d& d : r.refined.detections_on_v1)
      rear.push_back(io::GeoJsonPoint(frame, d, {{"x_m", RoundTo(d.x(), 1e-4)}, {"y_m", RoundTo(d.y(), 1e-4)}}));
    out.Add("rear_detections.geojson", io::GeoJsonCollection(frame, std::move(rear), {{"kind", "rear_lidar_detections_on_v1_trajectory"}}).dump() + "\n");
    out.Add("clusters.geojson", io::GeoJsonCollection(frame, std::move(features), {{"kind", "cluster_trace"}}).dump(1) + "\n");
  }
  out.Commit();

  std::printf("map %s -> %s/\n", o.log_file.c_str(), o.out_dir.c_str());
  std::printf("  trajectory %.1f m over %.1f s, pose error vs ground truth %.2f m RMS (max %.2f)\n",
              r.poses.track.LengthM(), r.log_duration_s, pose_errors.rmse_m, pose_errors.max_m);
  std::printf("  %d windows, %d clusters, %zu candidates (edge-rejected %d, wall-rejected %d, stems %d, duplicates %d)\n",
              s.windows, s.clusters, r.candidates.size(), s.edge_rejected, s.wall_rejected, s.stems, s.duplicates);
  std::printf("  landmarks: v1 %zu, v2 %zu (refinement: %s)\n", r.v1.size(), r.v2.size(), r.refinement.c_str());
  std::printf("  route: %zu nodes, %zu edges, %zu crossings (%d suggested, %d removed, %d annotated), %s\n",
              r.route.nodes.size(), r.route.edges.size(), r.route.crossings.size(), r.route.suggested_crossings,
              r.route.removed_crossings, r.route.annotated_crossings, r.route.closed_loop ? "closed loop" : "open");
  std::printf("  %.1f s wall, %.1fx real time\n", wall_s, r.log_duration_s / std::max(wall_s, 1e-9));
  io::Json last = {{"landmarks_v1", r.v1.size()}, {"landmarks_v2", r.v2.size()}, {"wall_s", RoundTo(wall_s, 1e-3)},
                   {"speed_vs_real_time", RoundTo(r.log_duration_s / std::max(wall_s, 1e-9), 1e-2)}, {"stage_s", stages}};
  last["route_nodes"] = r.route.nodes.size();
  last["route_edges"] = r.route.edges.size();
  last["trusted"] = r.quality.trusted;
  if (r.quality.assessed) {
    const mapping::MapQuality& q = r.quality;
    const std::string closure =
        q.closure_checked ? fmt::format("; lap closure: {} of {} poles seen again", q.closure_seen, q.closure_poles) : "";
    std::printf("  self-check: %s (anchors %.2f sigma RMS per axis, worst %.2f m; sightings %.3f m p95%s)\n",
                q.trusted ? "trusted" : "NOT TRUSTED", q.anchor_rms_sigmas, q.anchor_max_residual_m, q.sighting_p95_m,
                closure.c_str());
  }
  std::printf("%s\n", last.dump().c_str());
  if (!r.quality.trusted) {
    for (const std::string& w : r.quality.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::fprintf(stderr, "warning: the map in %s is not to be trusted (map.json: quality); exit status 3\n", o.out_dir.c_str());
    throw ExitStatus{3};
  }
}

struct EvalOptions {
  std::string map_dir;
  std::string truth_dir;
  std::string version = "v2";
  double match_radius_m = 0.5;
  double route_tolerance_m = 1.0;
  std::string along_log;  // score only the poles within reach_m of this log's true path
  double reach_m = 5.5;
};

void RunEval(const EvalOptions& o) {
  const std::filesystem::path dir(o.map_dir);
  if (!std::filesystem::is_directory(dir)) throw InputError(o.map_dir + ": not a folder (give the output of `sws map build`)");
  const std::filesystem::path file = dir / (o.version == "v1" ? "landmarks_v1.geojson" : "landmarks.geojson");
  const mapping::LandmarkMapFile map = mapping::ReadLandmarkMapGeoJson(file);
  mapping::GroundTruth truth = mapping::ReadGroundTruth(o.truth_dir);
  if (!o.along_log.empty()) {
    const io::LogReader log(o.along_log);
    const std::vector<Eigen::Vector2d> path = mapping::TruePath(log);
    if (path.empty()) throw InputError(o.along_log + ": --along needs a log with a ground_truth stream (a simulated drive)");
    truth = mapping::PolesAlong(truth, path, o.reach_m);
  }
  const std::filesystem::path truth_file = std::filesystem::path(o.truth_dir) / "landmarks.geojson";
  mapping::CheckSameWorld(map.identity, file.string(), mapping::ReadLandmarkMapGeoJson(truth_file).identity, truth_file.string());
  const mapping::LandmarkScore score = mapping::ScoreLandmarks(map.landmarks, truth, o.match_radius_m);
  io::Json j = mapping::ToJson(score);
  j["map"] = o.version;
  // The route network against the world's; false (with the reason) when either file is absent.
  const std::filesystem::path route_file = dir / "route.geojson", truth_route = std::filesystem::path(o.truth_dir) / "route.geojson";
  std::optional<mapping::RouteScore> route;
  if (!std::filesystem::exists(route_file)) {
    j["route"] = {{"error", route_file.string() + " is missing"}};
  } else if (!std::filesystem::exists(truth_route)) {
    j["route"] = {{"error", truth_route.string() + " is missing"}};
  } else {
    mapping::RouteScoreConfig route_config;
    route_config.distance_tolerance_m = o.route_tolerance_m;
    route = mapping::ScoreRoute(mapping::ReadRouteGeoJson(route_file).route, mapping::ReadRouteGeoJson(truth_route).route,
                                route_config);
    j["route"] = mapping::ToJson(*route);
  }
  j["route_matches_truth"] = route && route->matches_truth;

  std::printf("map %s (%s, %zu landmarks) against %s (%d poles)\n", o.map_dir.c_str(), o.version.c_str(),
              map.landmarks.size(), o.truth_dir.c_str(), score.truth_count);
  std::printf("  matched %d: recall %.3f, precision %.3f, %d false positives\n", score.matched, score.recall,
              score.precision, score.false_positives);
  std::printf("  error: mean %.3f m, median %.3f m, max %.3f m\n", score.mean_error_m, score.median_error_m,
              score.max_error_m);
  std::printf("  paper (Sect. 6.1): 186 of 187 found, 32 false positives removed by hand, mean error 0.66 m (max 1.15)\n");
  if (route) {
    std::printf("  route: %d nodes, %d edges vs truth %d, %d; Hausdorff %.2f m; crossings %d of %d found (%d extra, worst end %.2f m); length %.1f vs %.1f m\n",
                route->nodes, route->edges, route->truth_nodes, route->truth_edges, route->hausdorff_m, route->crossings_found,
                route->truth_crossings, route->crossings_extra, route->crossing_max_error_m, route->length_m, route->truth_length_m);
    std::string verdict = route->matches_truth ? "yes" : "no:";
    for (const std::string& f : route->failures) verdict += " " + f + ";";
    std::printf("  route matches truth (within %.2f m): %s\n", o.route_tolerance_m, verdict.c_str());
  } else {
    std::printf("  route: %s\n", j["route"]["error"].get<std::string>().c_str());
  }
  std::printf("%s\n", j.dump().c_str());
}

}  // namespace

void AddMapCommand(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Build a landmark map and route network from a trike log, and score it");
  map->require_subcommand(1);

  auto build = std::make_shared<BuildOptions>();
  CLI::App* b = map->add_subcommand(
      "build", "Trike log -> MAPDIR/landmarks_v1.geojson, landmarks.geojson (v2), route.geojson, map.json");
  b->add_option("log", build->log_file, "Trike log (.swslog) from `sws sim record --robot trike` or an import")->required();
  b->add_option("--out", build->out_dir, "Output folder (created if missing; written only when complete)")->required();
  b->add_option("--anchors", build->anchors_file, "Anchors YAML (satellite-tagged landmarks), e.g. WORLDDIR/anchors.yaml");
  b->add_option("--anchor-count", build->anchor_count,
                "Use only this many of the anchors, spread over the map (farthest-point sampling): the anchor study")
      ->check(CLI::Range(0, 100000));
  b->add_option("--annotations", build->annotations_file, "Route annotations YAML: crossings to add, redefine or remove; speed limits, stops, closures (docs/map-files.md)");
  b->add_option("--config", build->config_file, "Mapping parameters YAML (MapBuildConfig; defaults otherwise)");
  b->add_flag("--trace", build->trace, "Also write clusters.geojson: every cluster of every window with its gate verdict");
  b->callback([build] { RunBuild(*build); });

  auto eval = std::make_shared<EvalOptions>();
  CLI::App* e = map->add_subcommand("eval", "Score MAPDIR against a world's ground truth; last line is JSON");
  e->add_option("map_dir", eval->map_dir, "Output folder of `sws map build`")->required();
  e->add_option("--truth", eval->truth_dir, "Output folder of `sws world generate` (landmarks.geojson, route.geojson)")->required();
  e->add_option("--map", eval->version, "Which map to score")->check(CLI::IsMember({"v1", "v2"}))->default_val("v2");
  e->add_option("--match-radius", eval->match_radius_m, "A landmark matches a pole within this distance (m)")
      ->check(CLI::Range(0.01, 10.0))
      ->default_val(0.5);
  e->add_option("--route-tolerance", eval->route_tolerance_m,
                "The route matches the truth within this distance: geometry and crossing ends (m)")
      ->check(CLI::Range(0.01, 100.0))
      ->default_val(1.0);
  e->add_option("--along", eval->along_log,
                "Score only the poles within --reach of this log's true path (a drive through part of a world: city, tiny)");
  e->add_option("--reach", eval->reach_m, "With --along: how far from the path a pole counts (m; the side lidars' 5 m, plus their mount)")
      ->check(CLI::Range(0.1, 1000.0))
      ->default_val(5.5);
  e->callback([eval] { RunEval(*eval); });
}

}  // namespace sws::app
