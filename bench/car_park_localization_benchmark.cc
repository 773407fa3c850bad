// Localization on the ACFR Car Park set (../shared/datasets/acfr_car_park/SOURCE.md) against its
// 15 surveyed poles as the map: the chair's pole particle filter (stack/localization,
// section 5.4) fed the Ute's bicycle odometry and the poles the geometric scan pole detector
// finds in the raw scans (ScanPoleDetectorConfig::CarPark(); no intensity). The laser's track is
// scored against the RTK-grade GPS (RMSE, median, maximum), beside dead reckoning from the same
// start and the textbook EKF fed the intensity-flagged poles (0.122 m RMSE, 0.057 m median; dead
// reckoning 2.5 m RMSE, 7.8 m at the end).
//
//   build/bin/car_park_localization_benchmark [--data DIR] [--particles N] [--seed S] [--config YAML]
//
// Prints a summary and, last, one JSON line; exits 0 with a skip message when the data is absent.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/car_park_run.h"
#include "bench/trajectory_scoring.h"
#include "stack/common/config.h"
#include "stack/common/statistics.h"
#include "stack/localization/pole_particle_filter.h"
#include "stack/perception/scan_pole_detector.h"

int main(int argc, char** argv) {
  using sws::Rigid2d;
  using sws::Time;
  namespace loc = sws::localization;
  CLI::App app("The pole particle filter on the ACFR Car Park against its 15 surveyed poles, scored against the GPS");
  std::string data_dir = std::string(SWS_SOURCE_DIR) + "/../shared/datasets/acfr_car_park";
  std::string config_file;
  uint64_t seed = 1;
  int particles = 60;
  app.add_option("--data", data_dir, "dataset folder (SOURCE.md, text/)");
  app.add_option("--config", config_file, "PoleParticleFilterConfig YAML overriding the benchmark's settings");
  app.add_option("--particles", particles, "particles")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--seed", seed, "seed of the filter")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::is_directory(data_dir)) {
    std::printf("car_park_localization_benchmark: skipped: no Car Park data at %s\n", data_dir.c_str());
    return 0;
  }
  try {
    namespace import = sws::io::import;
    const import::CarParkData data = import::ReadCarPark(data_dir);
    const sws::bench::CarParkVehicle vehicle = sws::bench::UteVehicle();
    const sws::perception::ScanPoleDetector detector(sws::perception::ScanPoleDetectorConfig::CarPark());

    // The map: the surveyed poles (kinematic GPS, about 2 cm), 6 cm poles ("we are estimating the
    // centre of a 6 cm pole"); the detector places each at its nearest return, the pole's face.
    std::vector<loc::MapLandmark> landmarks;
    for (const import::SurveyedPole& p : data.poles) {
      loc::MapLandmark l;
      l.id = p.id;
      l.mean << p.east_north_m, 0.03;
      l.covariance = Eigen::Vector3d(0.02 * 0.02, 0.02 * 0.02, 0.0).asDiagonal();
      landmarks.push_back(l);
    }
    const loc::LandmarkGrid map(landmarks);
    // The measurement noise of the benchmark's EKF SLAM (docs/ekf-slam.md): 5 cm in range (an
    // interleaved 0.5 deg scan taken over 27 ms at up to 3 m/s), 1 deg in bearing; the detector
    // rarely knows a 6 cm pole's radius, so the signature carries little.
    loc::PoleParticleFilterConfig config;
    config.particles = particles;
    config.range_sigma_m = 0.05;
    config.bearing_sigma_rad = 0.0175;
    config.signature_sigma_m = 0.05;
    config.max_range_m = 30.0;
    config.expected_range_m = 15.0;
    config.field_of_view_rad = M_PI;
    // The Ute's odometry (a wheel encoder and the steering angle of a car) errs in its turns far
    // more than the chair's gyrodometry, whose error the filter's default a4 is: the paper's 0.1
    // (with 0.003 the estimate leaves the car park, 2.1 m RMSE).
    config.motion.a4 = 0.1;
    if (!config_file.empty()) {
      sws::ConfigReader reader = sws::ConfigReader::Open(config_file);
      reader.ReadInto(config);
    }

    const Rigid2d start = sws::bench::CarParkStartPose(data, vehicle);
    const Time t0 = data.gps.front().stamp;
    loc::PoleParticleFilter filter(map, config, sws::RandomStream(seed, "car_park_localization"));
    filter.Initialize(start, Eigen::Vector3d(0.03 * 0.03, 0.03 * 0.03, 0.02 * 0.02).asDiagonal());
    sws::bench::CarParkOdometry odometry(data, vehicle, t0);
    std::vector<std::pair<Time, Rigid2d>> track, dead_reckoning;
    Rigid2d dr = start;
    const auto run_start = std::chrono::steady_clock::now();
    int detections = 0, updates = 0, lost_updates = 0;
    const auto advance = [&](Time to) {
      odometry.AdvanceTo(to, [&](const loc::BicycleIncrement& inc, Time end) {
        const double dt = (end - (track.empty() ? t0 : track.back().first)).seconds();
        const Rigid2d& d = inc.previous_from_current;
        // The increment as the velocity model's (v, omega): the chord over dt, the turn over dt.
        const double sign = d.translation().x() < 0 ? -1.0 : 1.0;
        if (dt > 0) filter.Predict(sign * d.translation().norm() / dt, d.rotation() / dt, dt);
        dr = dr * d;
        track.push_back({end, filter.MeanPose()});
        dead_reckoning.push_back({end, dr});
      });
    };
    for (const sws::msgs::LaserScan& scan : data.scans) {
      if (scan.stamp < t0) continue;
      advance(scan.stamp);
      std::vector<loc::PoleMeasurement> z;
      for (const sws::msgs::PoleDetection& d : detector.Detect(scan).detections)
        z.push_back({d.range_m, d.bearing_rad, d.radius_m >= 0 ? d.radius_m : 0.03});
      detections += static_cast<int>(z.size());
      lost_updates += filter.Update(z, vehicle.base_from_laser).lost;
      ++updates;
      track.back().second = filter.MeanPose();
    }
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - run_start).count();

    const std::vector<double> errors = sws::bench::LaserErrorsAgainstGps(track, data.gps, vehicle.base_from_laser);
    const std::vector<double> dr_errors = sws::bench::LaserErrorsAgainstGps(dead_reckoning, data.gps, vehicle.base_from_laser);
    const double max_error = *std::max_element(errors.begin(), errors.end());
    std::printf("Car Park localization on the 15 surveyed poles (pole particle filter, %d particles, geometric detector, no "
                "intensity): %zu scans, %d detections, %zu GPS fixes scored\n",
                particles, data.scans.size(), detections, errors.size());
    std::printf("  laser vs GPS: RMSE %.3f m, median %.3f m, max %.3f m (textbook EKF with intensity: 0.122 m, 0.057 m)\n",
                sws::RootMeanSquare(errors), sws::Median(errors), max_error);
    std::printf("  dead reckoning: RMSE %.3f m, %.3f m at the end (reference: 2.5 m, 7.8 m); lost at %d of %d updates; %.3f s\n",
                sws::RootMeanSquare(dr_errors), dr_errors.back(), lost_updates, updates, run_s);
    nlohmann::ordered_json out;
    out["benchmark"] = "car_park_localization";
    out["rmse_m"] = sws::RootMeanSquare(errors);
    out["median_error_m"] = sws::Median(errors);
    out["max_error_m"] = max_error;
    out["dead_reckoning_rmse_m"] = sws::RootMeanSquare(dr_errors);
    out["dead_reckoning_final_error_m"] = dr_errors.back();
    out["gps_fixes"] = errors.size();
    out["detections"] = detections;
    out["lost_updates"] = lost_updates;
    out["updates"] = updates;
    out["run_time_s"] = run_s;
    out["seed"] = seed;
    out["config"] = sws::JsonArchive::ToJson(config);
    std::printf("%s\n", out.dump().c_str());
  } catch (const sws::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
