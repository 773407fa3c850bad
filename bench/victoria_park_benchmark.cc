// Quality and speed benchmark of the EKF SLAM (stack/mapping/ekf_slam.h) on the Sydney Victoria
// Park set (../shared/datasets/victoria_park/SOURCE.md): no prior map, the ACFR tree detections
// and the Ute's bicycle odometry; the trajectory is scored against the GPS after a robust best-fit
// rigid alignment, beside dead reckoning on the same odometry. Headline: the fixes that pass the
// jump filter and lie outside the stretch SOURCE.md documents as failing (1020-1110 s); also
// printed: an automatic failing-receiver filter (GPS + odometry only, sensitive to its jump
// threshold), the jump filter alone, and every fix.
//
//   build/bin/victoria_park_benchmark [--data DIR] [--out DIR]
//
// Prints a human-readable summary and, last, one JSON line. Exits 0 with a skip message when the
// data folder is absent. --out writes trajectory.tum, dead_reckoning.tum, gps.csv and
// landmarks.csv (all in the GPS frame) for plotting.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/import/acfr_victoria_park.h"
#include "stack/io/output_files.h"
#include "stack/io/tum_trajectory.h"
#include "stack/localization/bicycle_model.h"
#include "bench/trajectory_scoring.h"
#include "stack/mapping/ekf_slam.h"

namespace {

using sws::bench::FitRigid;
using sws::bench::FitRigidRobust;
using sws::Median;
using sws::bench::Percentile;
using sws::RootMeanSquare;

using sws::Rigid2d;
using sws::Time;

// SOURCE.md: "from about 1020 s to 1110 s [the GPS] runs 6-10 m east of any consistent
// trajectory, with abrupt 2-4 m steps, and a jump filter does not remove that segment."
constexpr double kGpsFailureFromS = 1020.0, kGpsFailureToS = 1110.0;

struct Stamped {
  Time t;
  Rigid2d pose;  // map_from_base
};

// Pose at t, linear interpolation between the samples around it (the trajectory is dense: 40 Hz).
Rigid2d PoseAt(const std::vector<Stamped>& track, Time t) {
  auto it = std::upper_bound(track.begin(), track.end(), t, [](Time a, const Stamped& s) { return a < s.t; });
  if (it == track.begin()) return track.front().pose;
  if (it == track.end()) return track.back().pose;
  const Stamped& b = *it;
  const Stamped& a = *(it - 1);
  const double span = (b.t - a.t).seconds();
  const double f = span > 0 ? (t - a.t).seconds() / span : 0.0;
  return Rigid2d(a.pose.translation() + f * (b.pose.translation() - a.pose.translation()),
                 a.pose.rotation() + f * sws::AngleDifference(b.pose.rotation(), a.pose.rotation()));
}

// The jump filter: a fix is kept when it agrees, within `threshold_m`, with dead reckoning
// rigidly fitted (least squares, then refitted without the fixes more than 3 median residuals
// or 0.5 m off) to the fixes within +-window_s; fixes with fewer than 5 neighbours in their
// window cannot be checked and are dropped. It uses only GPS and odometry, never the SLAM result.
std::vector<bool> JumpFilter(const std::vector<sws::io::import::LocalFix>& gps, const std::vector<Stamped>& dead_reckoning,
                             const Eigen::Vector2d& point, double window_s, double threshold_m,
                             std::vector<double>* residuals = nullptr) {
  if (residuals) residuals->assign(gps.size(), 0.0);
  std::vector<Eigen::Vector2d> dr(gps.size());
  for (size_t i = 0; i < gps.size(); ++i) dr[i] = PoseAt(dead_reckoning, gps[i].stamp) * point;
  std::vector<bool> keep(gps.size(), false);
  size_t lo = 0, hi = 0;
  for (size_t i = 0; i < gps.size(); ++i) {
    const double t = gps[i].stamp.seconds();
    while (gps[lo].stamp.seconds() < t - window_s) ++lo;
    while (hi < gps.size() && gps[hi].stamp.seconds() <= t + window_s) ++hi;
    if (hi - lo < 5) continue;
    std::vector<Eigen::Vector2d> p(dr.begin() + lo, dr.begin() + hi), g;
    for (size_t j = lo; j < hi; ++j) g.push_back(gps[j].east_north_m);
    std::vector<double> w(p.size(), 1.0);
    Rigid2d fit = FitRigid(p, g, w);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<double> r(p.size());
      for (size_t j = 0; j < p.size(); ++j) r[j] = (g[j] - fit * p[j]).norm();
      const double cut = std::max(0.5, 3.0 * Median(r));
      for (size_t j = 0; j < p.size(); ++j) w[j] = r[j] <= cut ? 1.0 : 0.0;
      if (std::accumulate(w.begin(), w.end(), 0.0) < 3) break;
      fit = FitRigid(p, g, w);
    }
    const double residual = (gps[i].east_north_m - fit * dr[i]).norm();
    if (residuals) (*residuals)[i] = residual;
    keep[i] = residual <= threshold_m;
  }
  return keep;
}

// The failing-receiver filter. The jump filter sees a jump, not a receiver that has locked onto a
// wrong (multipath) solution and drifts with it: SOURCE.md's 1020-1110 s stretch runs 6-10 m off
// for 90 s, and its fixes agree with the odometry's shape over windows of 10 to 200 s (the dead
// reckoning itself drifts by metres over the longer ones), so no window test on the odometry
// separates them. What marks it is that the receiver keeps jumping: a failing receiver jumps
// again and again. Rule: a big jump is a fix more than big_jump_m off the jump filter's local
// odometry fit; jumps at most chain_gap_s apart form a chain; a chain holding at least
// min_episodes episodes (jumps more than 3 s apart) is a failing stretch, dropped from its first to
// its last jump plus margin_s either side. A lone jump is left to the jump filter. GPS and odometry
// only, never the SLAM estimate.
struct FailingReceiverConfig {
  double big_jump_m = 2.0;   // twice the jump filter's threshold
  double chain_gap_s = 40.0;
  int min_episodes = 3;
  double margin_s = 15.0;
};

std::vector<std::pair<double, double>> FailingReceiverSpans(const std::vector<sws::io::import::LocalFix>& gps,
                                                            const std::vector<double>& jump_residuals,
                                                            const FailingReceiverConfig& config) {
  std::vector<double> jumps;  // times of the big jumps
  for (size_t i = 0; i < gps.size(); ++i) {
    if (jump_residuals[i] > config.big_jump_m) jumps.push_back(gps[i].stamp.seconds());
  }
  std::vector<std::pair<double, double>> spans;
  size_t a = 0;
  while (a < jumps.size()) {
    size_t b = a;
    int episodes = 1;
    while (b + 1 < jumps.size() && jumps[b + 1] - jumps[b] <= config.chain_gap_s) {
      if (jumps[b + 1] - jumps[b] > 3.0) ++episodes;
      ++b;
    }
    if (episodes >= config.min_episodes) spans.push_back({jumps[a] - config.margin_s, jumps[b] + config.margin_s});
    a = b + 1;
  }
  return spans;
}

struct Score {
  Rigid2d gps_from_map;
  std::vector<double> errors;  // per kept fix
};

// Errors of a trajectory's point `base_from_point` against the kept fixes after the robust fit.
Score ScoreTrajectory(const std::vector<Stamped>& track, const std::vector<sws::io::import::LocalFix>& gps,
                      const std::vector<bool>& keep, const Eigen::Vector2d& base_point) {
  std::vector<Eigen::Vector2d> p, g;
  Score s;
  for (size_t i = 0; i < gps.size(); ++i) {
    if (!keep[i] || gps[i].stamp < track.front().t || gps[i].stamp > track.back().t) continue;
    p.push_back(PoseAt(track, gps[i].stamp) * base_point);
    g.push_back(gps[i].east_north_m);
  }
  s.gps_from_map = FitRigidRobust(p, g, 1.0);
  for (size_t i = 0; i < p.size(); ++i) s.errors.push_back((g[i] - s.gps_from_map * p[i]).norm());
  return s;
}

void WriteTum(const std::filesystem::path& file, const std::vector<Stamped>& track, const Rigid2d& gps_from_map) {
  std::vector<sws::io::StampedPose> poses;
  for (const Stamped& s : track) poses.push_back(sws::io::Planar(s.t, gps_from_map * s.pose));
  sws::io::WriteFileAtomically(file, sws::io::TumTrajectory(poses, "GPS frame"));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("EKF SLAM on the Victoria Park trees: landmarks, trajectory error against GPS, run time");
  std::string data_dir = std::string(SWS_SOURCE_DIR) + "/../shared/datasets/victoria_park";
  std::string out_dir;
  std::string config_file;
  double max_range_m = 40.0;
  double sigma_speed_mps = 0.7, sigma_steering_rad = 0.12;
  app.add_option("--data", data_dir, "dataset folder (SOURCE.md, text/, tree_detections/)");
  app.add_option("--out", out_dir, "write trajectory.tum, dead_reckoning.tum, gps.csv, landmarks.csv here");
  app.add_option("--config", config_file, "EkfSlamConfig YAML overriding the benchmark's settings");
  app.add_option("--max-range", max_range_m, "ignore detections beyond this range (m)");
  app.add_option("--sigma-speed", sigma_speed_mps, "odometry: 1-sigma encoder speed noise per 40 Hz step (m/s)");
  app.add_option("--sigma-steering", sigma_steering_rad, "odometry: 1-sigma steering noise per 40 Hz step (rad)");
  FailingReceiverConfig failing;
  app.add_option("--big-jump", failing.big_jump_m, "GPS failing-receiver filter: a jump is a fix this far off the local fit (m)");
  app.add_option("--chain-gap", failing.chain_gap_s, "GPS failing-receiver filter: jumps at most this far apart chain (s)");
  app.add_option("--chain-min", failing.min_episodes, "GPS failing-receiver filter: episodes that make a chain a failure");
  app.add_option("--margin", failing.margin_s, "GPS failing-receiver filter: also drop this long either side (s)");
  CLI11_PARSE(app, argc, argv);

  if (!std::filesystem::is_directory(data_dir)) {
    std::printf("victoria_park_benchmark: skipped: no Victoria Park data at %s\n", data_dir.c_str());
    return 0;
  }
  try {
    namespace import = sws::io::import;
    using sws::mapping::EkfSlam;
    const auto read_start = std::chrono::steady_clock::now();
    const import::VictoriaParkData data = import::ReadVictoriaPark(data_dir);
    const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - read_start).count();

    const import::UteGeometry ute;
    sws::localization::BicycleModelConfig bicycle_config;
    bicycle_config.wheelbase_m = ute.wheelbase_m;
    bicycle_config.encoder_offset_m = ute.encoder_offset_m;
    bicycle_config.sigma_speed_mps = sigma_speed_mps;
    bicycle_config.sigma_steering_rad = sigma_steering_rad;
    const sws::localization::BicycleModel bicycle(bicycle_config);
    const Rigid2d base_from_laser(ute.laser_a_m, ute.laser_b_m, 0.0);

    sws::mapping::EkfSlamConfig config;
    config.add_unmatched = true;
    config.sigma_range_m = 1.0;
    config.sigma_bearing_rad = 0.03;
    config.sigma_signature_m = 0.1;
    config.max_range_m = max_range_m;
    config.candidate_min_sightings = 3;
    config.candidate_match_radius_m = 1.0;
    config.candidate_max_travel_m = 10.0;
    config.candidate_max_missed_updates = 10;
    if (!config_file.empty()) {
      sws::ConfigReader reader = sws::ConfigReader::Open(config_file);
      reader.ReadInto(config);
    }

    // The SLAM loop: odometry is held over each 40 Hz interval and cut at every scan time.
    const auto run_start = std::chrono::steady_clock::now();
    EkfSlam ekf(Rigid2d(), Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal(), config);
    std::vector<Stamped> track, dead_reckoning;
    track.reserve(data.odometry.size() + data.trees.size());
    dead_reckoning.reserve(data.odometry.size());
    Rigid2d dr_pose;
    const auto& odometry = data.odometry;
    size_t k = 0;
    Time now = odometry.front().stamp;
    track.push_back({now, ekf.Pose()});
    dead_reckoning.push_back({now, dr_pose});
    const auto advance = [&](Time to) {
      while (now < to && k < odometry.size()) {
        const Time next = k + 1 < odometry.size() ? odometry[k + 1].stamp : to;
        const Time end = std::min(next, to);
        if (end > now) {
          const auto inc = bicycle.Increment(odometry[k].speed_mps, odometry[k].steering_rad, end - now);
          ekf.Predict(inc.previous_from_current, inc.covariance);
          dr_pose = dr_pose * inc.previous_from_current;
          track.push_back({end, ekf.Pose()});
          dead_reckoning.push_back({end, dr_pose});
        }
        now = end;
        if (end == next) ++k;
      }
    };
    sws::mapping::EkfSlamUpdateStats total;
    std::vector<sws::mapping::Observation> observations;
    for (const sws::msgs::PoleDetections& scan : data.trees) {
      advance(scan.stamp);
      observations.clear();
      for (const sws::msgs::PoleDetection& d : scan.detections) {
        observations.push_back({d.range_m, d.bearing_rad, d.radius_m});
      }
      const auto s = ekf.Update(observations, base_from_laser);
      total.discarded += s.discarded;
      total.updated += s.updated;
      total.candidate += s.candidate;
      total.added += s.added;
      if (!track.empty() && track.back().t == scan.stamp) track.pop_back();
      track.push_back({scan.stamp, ekf.Pose()});
    }
    advance(odometry.back().stamp);
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

    // Scoring against GPS. The antenna's place on the Ute is not documented; the point scored is
    // the laser (the vehicle point of the ACFR reference filter).
    const Eigen::Vector2d scored_point = base_from_laser.translation();
    std::vector<double> jump_residuals;
    const std::vector<bool> jump_keep = JumpFilter(data.gps, dead_reckoning, scored_point, 5.0, 1.0, &jump_residuals);
    const std::vector<std::pair<double, double>> failing_spans = FailingReceiverSpans(data.gps, jump_residuals, failing);
    std::vector<bool> keep = jump_keep;
    for (size_t i = 0; i < data.gps.size(); ++i) {
      const double t = data.gps[i].stamp.seconds();
      for (const auto& [from, to] : failing_spans) keep[i] = keep[i] && !(t >= from && t <= to);
    }
    std::vector<bool> documented_keep = jump_keep;
    for (size_t i = 0; i < data.gps.size(); ++i) {
      const double t = data.gps[i].stamp.seconds();
      documented_keep[i] = documented_keep[i] && !(t >= kGpsFailureFromS && t <= kGpsFailureToS);
    }
    const int kept_jump = static_cast<int>(std::count(jump_keep.begin(), jump_keep.end(), true));
    const int kept = static_cast<int>(std::count(keep.begin(), keep.end(), true));
    const int kept_documented = static_cast<int>(std::count(documented_keep.begin(), documented_keep.end(), true));
    const std::vector<bool> all(data.gps.size(), true);
    const Score slam = ScoreTrajectory(track, data.gps, documented_keep, scored_point);
    const Score slam_auto = ScoreTrajectory(track, data.gps, keep, scored_point);
    const Score dr = ScoreTrajectory(dead_reckoning, data.gps, documented_keep, scored_point);
    const Score slam_jump = ScoreTrajectory(track, data.gps, jump_keep, scored_point);
    const Score slam_all = ScoreTrajectory(track, data.gps, all, scored_point);

    const sws::mapping::LandmarkMap landmarks = ekf.Landmarks();
    // Whether the landmark count is that of distinct trees: how often each was seen, and how
    // close the nearest other landmark is (a tree mapped twice after drift shows as a close pair).
    const auto seen_at_least = [&](int n) {
      return static_cast<int>(std::count_if(landmarks.begin(), landmarks.end(), [&](const auto& l) { return l.observations >= n; }));
    };
    int close_pairs = 0;
    std::vector<double> nearest;
    for (size_t a = 0; a < landmarks.size(); ++a) {
      double best = 1e300;
      for (size_t b = 0; b < landmarks.size(); ++b) {
        if (a == b) continue;
        const double d = (landmarks[a].position_m - landmarks[b].position_m).norm();
        best = std::min(best, d);
        close_pairs += b > a && d < 3.0;
      }
      nearest.push_back(best);
    }

    std::printf("Victoria Park EKF SLAM (no prior map): %zu odometry rows, %zu scans with trees, %zu GPS fixes\n",
                data.odometry.size(), data.trees.size(), data.gps.size());
    std::printf("  landmarks %zu (candidates pending %d); observations: %d updates, %d discarded, %d candidate sightings\n",
                landmarks.size(), ekf.CandidateCount(), total.updated, total.discarded, total.candidate);
    std::printf("  landmarks seen >= 5 times %d, >= 20 times %d, >= 50 times %d; nearest other landmark: median %.1f m,"
                " %d pairs closer than 3 m\n",
                seen_at_least(5), seen_at_least(20), seen_at_least(50), Median(nearest), close_pairs);
    std::printf("  GPS: %d of %zu fixes pass the jump filter (+-5 s dead-reckoning fit of the laser point, 1.0 m);\n"
                "       %d of them outside SOURCE.md's failing stretch %.0f-%.0f s;\n"
                "       %d outside the automatic failing-receiver stretches:",
                kept_jump, data.gps.size(), kept_documented, kGpsFailureFromS, kGpsFailureToS, kept);
    for (const auto& [from, to] : failing_spans) std::printf(" %.0f-%.0f s", from, to);
    std::printf("\n");
    const auto print_score = [](const char* what, const Score& score) {
      std::printf("  SLAM vs %-38s RMSE %.3f m, median %.3f m, p90 %.3f m, max %.3f m (%zu fixes)\n", what,
                  RootMeanSquare(score.errors), Median(score.errors), Percentile(score.errors, 0.9),
                  *std::max_element(score.errors.begin(), score.errors.end()), score.errors.size());
    };
    print_score("GPS, jump filter + documented failure:", slam);
    print_score("GPS, jump + automatic failing filter:", slam_auto);
    print_score("GPS, jump filter only:", slam_jump);
    print_score("GPS, every fix (no filter):", slam_all);
    std::printf("  dead reckoning vs GPS:                 RMSE %.3f m, median %.3f m\n", RootMeanSquare(dr.errors), Median(dr.errors));
    std::printf("  run time %.2f s (SLAM loop, one core) + %.2f s reading the text files\n", run_s, read_s);

    if (!out_dir.empty()) {
      std::filesystem::create_directories(out_dir);
      WriteTum(std::filesystem::path(out_dir) / "trajectory.tum", track, slam.gps_from_map);
      WriteTum(std::filesystem::path(out_dir) / "dead_reckoning.tum", dead_reckoning, dr.gps_from_map);
      std::ofstream gps(std::filesystem::path(out_dir) / "gps.csv");
      gps << "t_s,east_m,north_m,kept,slam_east_m,slam_north_m\n";
      for (size_t i = 0; i < data.gps.size(); ++i) {
        const Eigen::Vector2d p = slam.gps_from_map * (PoseAt(track, data.gps[i].stamp) * scored_point);
        char line[200];
        std::snprintf(line, sizeof line, "%.3f,%.4f,%.4f,%d,%.4f,%.4f\n", data.gps[i].stamp.seconds(),
                      data.gps[i].east_north_m.x(), data.gps[i].east_north_m.y(), documented_keep[i] ? 1 : 0, p.x(), p.y());
        gps << line;
      }
      std::ofstream lm(std::filesystem::path(out_dir) / "landmarks.csv");
      lm << "id,east_m,north_m,sigma_m,radius_m,observations\n";
      for (const auto& l : landmarks) {
        const Eigen::Vector2d p = slam.gps_from_map * l.position_m;
        char line[200];
        std::snprintf(line, sizeof line, "%d,%.4f,%.4f,%.4f,%.4f,%d\n", l.id, p.x(), p.y(),
                      std::sqrt(l.covariance_m2.trace() / 2), l.signature_m, l.observations);
        lm << line;
      }
      std::printf("  wrote %s/{trajectory.tum,dead_reckoning.tum,gps.csv,landmarks.csv}\n", out_dir.c_str());
    }

    nlohmann::ordered_json j;
    j["benchmark"] = "victoria_park_ekf_slam";
    j["landmarks"] = landmarks.size();
    j["landmarks_seen_5"] = seen_at_least(5);
    j["landmarks_seen_20"] = seen_at_least(20);
    j["landmarks_seen_50"] = seen_at_least(50);
    j["landmark_nearest_median_m"] = Median(nearest);
    j["landmark_pairs_within_3m"] = close_pairs;
    j["rmse_m"] = RootMeanSquare(slam.errors);
    j["median_m"] = Median(slam.errors);
    j["p90_m"] = Percentile(slam.errors, 0.9);
    j["max_m"] = *std::max_element(slam.errors.begin(), slam.errors.end());
    j["gps_fixes_kept"] = kept_documented;
    j["gps_documented_failure_s"] = {kGpsFailureFromS, kGpsFailureToS};
    j["rmse_automatic_failing_filter_m"] = RootMeanSquare(slam_auto.errors);
    j["median_automatic_failing_filter_m"] = Median(slam_auto.errors);
    j["gps_fixes_automatic_failing_filter"] = kept;
    j["gps_failing_spans_s"] = failing_spans;
    j["rmse_jump_filter_only_m"] = RootMeanSquare(slam_jump.errors);
    j["median_jump_filter_only_m"] = Median(slam_jump.errors);
    j["gps_fixes_jump_filter_only"] = kept_jump;
    j["rmse_all_fixes_m"] = RootMeanSquare(slam_all.errors);
    j["median_all_fixes_m"] = Median(slam_all.errors);
    j["dead_reckoning_rmse_m"] = RootMeanSquare(dr.errors);
    j["dead_reckoning_median_m"] = Median(dr.errors);
    j["gps_fixes"] = data.gps.size();
    j["updates"] = total.updated;
    j["discarded"] = total.discarded;
    j["run_time_s"] = run_s;
    j["read_time_s"] = read_s;
    j["config"] = sws::JsonArchive::ToJson(config);
    std::printf("%s\n", j.dump().c_str());
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
