// Quality benchmark of the EKF SLAM (stack/mapping/ekf_slam.h) on the ACFR Car Park set
// (../shared/datasets/acfr_car_park/SOURCE.md): no prior map, poles from the geometric scan pole
// detector (ScanPoleDetectorConfig::CarPark(): each pole at its nearest return; no intensity),
// the Ute's bicycle odometry. The map
// frame is the GPS frame: the laser (where the antenna sits) starts at the first GPS fix, and the
// heading is the first 2 m of GPS motion corrected by the dead-reckoned motion of the laser over
// the same interval (which holds the slip angle at the laser). The map is scored against the 15
// surveyed poles without alignment and after a best-fit rigid alignment.
//
//   build/bin/car_park_slam_benchmark [--data DIR] [--detector carpark|strict|confirmed|confirmed-strict]
//                                     [--push-back M] [--config YAML]
//
// Prints a summary and, last, one JSON line; exits 0 with a skip message when the data is absent.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/common/rigid_transform.h"
#include "stack/io/import/acfr_car_park.h"
#include "stack/localization/bicycle_model.h"
#include "bench/car_park_run.h"
#include "bench/trajectory_scoring.h"
#include "stack/mapping/ekf_slam.h"
#include "stack/perception/scan_pole_detector.h"

namespace {

using sws::Rigid2d;
using sws::Time;

using sws::bench::FitRigid;
using sws::RootMeanSquare;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("EKF SLAM on the ACFR Car Park: map error against the 15 surveyed poles");
  std::string data_dir = std::string(SWS_SOURCE_DIR) + "/../shared/datasets/acfr_car_park";
  std::string config_file;
  double match_radius_m = 1.0;
  app.add_option("--data", data_dir, "dataset folder (SOURCE.md, text/)");
  app.add_option("--config", config_file, "EkfSlamConfig YAML overriding the benchmark's settings");
  app.add_option("--match-radius", match_radius_m, "a surveyed pole's map landmark is the nearest within this (m)");
  bool circle_fit = false;
  app.add_option("--circle-fit", circle_fit, "centre of clusters of 5+ points from the detector's circle fit");
  std::string detector_name = "carpark";
  app.add_option("--detector", detector_name,
                 "carpark (ScanPoleDetectorConfig::CarPark), strict (CarParkStrict), confirmed / confirmed-strict "
                 "(ScanPoleConfirmerConfig::CarPark / CarParkStrict over the odometry)")
      ->check(CLI::IsMember({"carpark", "strict", "confirmed", "confirmed-strict"}));
  double push_back_m = 0.0;
  app.add_option("--push-back", push_back_m,
                 "added to every detection's range (m): 0.03 turns the nearest return into the geometric centre of "
                 "a 6 cm pole");
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::is_directory(data_dir)) {
    std::printf("car_park_slam_benchmark: skipped: no Car Park data at %s\n", data_dir.c_str());
    return 0;
  }
  try {
    namespace import = sws::io::import;
    const import::CarParkData data = import::ReadCarPark(data_dir);
    const sws::bench::CarParkVehicle vehicle = sws::bench::UteVehicle();  // the reference EKF's 0.7 m/s, 7 deg
    const Rigid2d& base_from_laser = vehicle.base_from_laser;
    // The detector's presets place each pole at its nearest return along the cluster's mean
    // bearing (no circle fit: a 6 cm pole gives two to six points spread over the beam footprint,
    // not its arc). That point is the pole's face; the benchmark adds nothing to it by default
    // (--push-back): the surveyed positions agree with the face, and every run here maps the
    // poles closer to the survey after alignment without the 3 cm (docs/ekf-slam.md, Car Park).
    // --circle-fit restores the circle fit of clusters of 5+ points.
    const bool strict = detector_name == "strict" || detector_name == "confirmed-strict";
    const bool confirmed = detector_name == "confirmed" || detector_name == "confirmed-strict";
    sws::perception::ScanPoleDetectorConfig detector_config =
        strict ? sws::perception::ScanPoleDetectorConfig::CarParkStrict() : sws::perception::ScanPoleDetectorConfig::CarPark();
    sws::perception::ScanPoleConfirmerConfig confirmer_config = strict
                                                                     ? sws::perception::ScanPoleConfirmerConfig::CarParkStrict()
                                                                     : sws::perception::ScanPoleConfirmerConfig::CarPark();
    detector_config.min_circle_points = circle_fit ? 5 : 1000;
    confirmer_config.detector.min_circle_points = detector_config.min_circle_points;
    const sws::perception::ScanPoleDetector detector(detector_config);
    sws::perception::ScanPoleConfirmer confirmer(confirmer_config);

    sws::mapping::EkfSlamConfig config;
    config.add_unmatched = true;
    // Range: the SICK reads to 1 cm, but in its 0.5 deg mode a scan interleaves two 1 deg sweeps
    // (about 13 ms apart, 27 ms in all) taken while the Ute moves at up to 3 m/s, so a pole's
    // neighbouring beams (and its nearest return) come from laser positions some 3-8 cm apart;
    // the scans are not de-skewed and the laser-odometry sync is unknown: 5 cm. 2 cm (the cm
    // resolution alone) made the filter overconfident: loop closures jerked the pose by up to
    // 0.5 m and 0.04 rad in one scan and the whole map turned by 0.03 rad (docs/ekf-slam.md).
    // Bearing: 0.5 deg beams, about 1 deg footprint, yaw during the sweep: 1 deg (the reference's).
    config.sigma_range_m = 0.05;
    config.sigma_bearing_rad = 0.0175;
    config.sigma_signature_m = 0.03;
    config.max_range_m = 30.0;
    config.candidate_min_sightings = 3;
    config.candidate_match_radius_m = 0.5;
    if (!config_file.empty()) {
      sws::ConfigReader reader = sws::ConfigReader::Open(config_file);
      reader.ReadInto(config);
    }

    const import::LocalFix& start = data.gps.front();
    const Rigid2d map_from_base_start = sws::bench::CarParkStartPose(data, vehicle);
    const double sigma_heading = 0.02;  // 2 m chord against 2-3 cm GPS noise and odometry error

    const auto run_start = std::chrono::steady_clock::now();
    sws::mapping::EkfSlam ekf(map_from_base_start,
                              Eigen::Vector3d(0.03 * 0.03, 0.03 * 0.03, sigma_heading * sigma_heading).asDiagonal(),
                              config);
    sws::bench::CarParkOdometry odometry(data, vehicle, start.stamp);
    std::vector<std::pair<Time, Rigid2d>> track;
    Rigid2d odom_from_base;
    const auto advance = [&](Time to) {
      odometry.AdvanceTo(to, [&](const sws::localization::BicycleIncrement& inc, Time end) {
        ekf.Predict(inc.previous_from_current, inc.covariance);
        odom_from_base = odom_from_base * inc.previous_from_current;  // dead reckoning, for the confirmer
        track.push_back({end, ekf.Pose()});
      });
    };
    sws::mapping::EkfSlamUpdateStats total;
    int detections = 0;
    std::vector<sws::mapping::Observation> observations;
    for (const sws::msgs::LaserScan& scan : data.scans) {
      if (scan.stamp < start.stamp) continue;
      advance(scan.stamp);
      observations.clear();
      // The confirmer sees the odometry alone (not the filter's pose): detection stays independent
      // of the SLAM.
      const sws::msgs::PoleDetections poles =
          confirmed ? confirmer.Update(scan, odom_from_base * base_from_laser) : detector.Detect(scan);
      for (const sws::msgs::PoleDetection& d : poles.detections) {
        const bool known = d.radius_m >= 0;
        // An unknown radius: a weightless signature (sigma 10 m) at the poles' 3 cm.
        observations.push_back({d.range_m + (known ? 0.0 : push_back_m), d.bearing_rad, known ? d.radius_m : 0.03, 0.0,
                                0.0, known ? 0.0 : 10.0});
      }
      detections += static_cast<int>(observations.size());
      const auto s = ekf.Update(observations, base_from_laser);
      total.updated += s.updated;
      total.discarded += s.discarded;
      total.candidate += s.candidate;
      track.push_back({scan.stamp, ekf.Pose()});
    }
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

    // Score: each surveyed pole against its nearest map landmark within the match radius.
    const sws::mapping::LandmarkMap map = ekf.Landmarks();
    // One-to-one: every (pole, landmark) pair within the match radius, nearest first; each pole
    // and each landmark is taken once.
    std::vector<std::tuple<double, int, int>> candidates;  // (distance, pole, landmark)
    for (int p = 0; p < static_cast<int>(data.poles.size()); ++p) {
      for (int i = 0; i < static_cast<int>(map.size()); ++i) {
        const double d = (map[i].position_m - data.poles[p].east_north_m).norm();
        if (d <= match_radius_m) candidates.push_back({d, p, i});
      }
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<bool> used(map.size(), false), pole_done(data.poles.size(), false);
    std::vector<std::pair<int, int>> matches;  // (pole, landmark)
    for (const auto& [d, p, i] : candidates) {
      if (pole_done[p] || used[i]) continue;
      pole_done[p] = used[i] = true;
      matches.push_back({p, i});
    }
    std::sort(matches.begin(), matches.end());
    std::vector<Eigen::Vector2d> truth, estimate;
    for (const auto& [p, i] : matches) {
      truth.push_back(data.poles[p].east_north_m);
      estimate.push_back(map[i].position_m);
    }
    std::vector<double> raw, aligned;
    const Rigid2d truth_from_map = truth.size() >= 2 ? FitRigid(estimate, truth) : Rigid2d();
    for (size_t i = 0; i < truth.size(); ++i) {
      raw.push_back((estimate[i] - truth[i]).norm());
      aligned.push_back((truth_from_map * estimate[i] - truth[i]).norm());
    }
    for (size_t i = 0; i < matches.size(); ++i) {
      std::printf("  pole %2d: landmark %3d seen %3d times, error %.3f m, aligned %.3f m\n", data.poles[matches[i].first].id,
                  map[matches[i].second].id, map[matches[i].second].observations, raw[i], aligned[i]);
    }
    const int others = static_cast<int>(std::count(used.begin(), used.end(), false));
    // Trajectory of the laser (the antenna) against the RTK-grade GPS, no alignment.
    const std::vector<double> trajectory = sws::bench::LaserErrorsAgainstGps(track, data.gps, base_from_laser);

    std::printf("Car Park EKF SLAM (no prior map, geometric pole detector %s, no intensity): %zu scans, %d detections\n",
                detector_name.c_str(), data.scans.size(), detections);
    std::printf("  map: %zu landmarks; %zu of %zu surveyed poles mapped within %.1f m; %d other landmarks\n",
                map.size(), truth.size(), data.poles.size(), match_radius_m, others);
    std::printf("  pole RMSE without alignment %.3f m; after a best-fit rigid alignment %.3f m (the alignment: %.4f rad, "
                "%.3f m)\n",
                RootMeanSquare(raw), RootMeanSquare(aligned), truth_from_map.rotation(), truth_from_map.translation().norm());
    std::printf("  laser trajectory vs GPS, no alignment: RMSE %.3f m; run time %.3f s\n", RootMeanSquare(trajectory), run_s);
    nlohmann::ordered_json out;
    out["benchmark"] = "car_park_ekf_slam";
    out["landmarks"] = map.size();
    out["surveyed_poles_mapped"] = truth.size();
    out["other_landmarks"] = others;
    out["rmse_m"] = RootMeanSquare(raw);
    out["rmse_aligned_m"] = RootMeanSquare(aligned);
    out["trajectory_rmse_m"] = RootMeanSquare(trajectory);
    out["updates"] = total.updated;
    out["discarded"] = total.discarded;
    out["run_time_s"] = run_s;
    out["alignment_rotation_rad"] = truth_from_map.rotation();
    out["alignment_translation_m"] = truth_from_map.translation().norm();
    out["detector"] = detector_name;
    out["push_back_m"] = push_back_m;
    out["circle_fit"] = circle_fit;
    out["matching"] = "one-to-one, nearest first, within match radius";
    out["match_radius_m"] = match_radius_m;
    out["config"] = sws::JsonArchive::ToJson(config);
    std::printf("%s\n", out.dump().c_str());
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
