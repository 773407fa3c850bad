// A localization run on a recorded chair log (paper sections 5.1-5.4, 6.2): wheel + gyro odometry,
// the nodding lidar's sweeps, pole segmentation on them, and the pole particle filter on a
// landmark map (a map built by `sws map build`, or a world's ground truth), scored against the
// log's ground truth when it has one. What `sws localize` runs (docs/localization.md).
#pragma once

#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/sensor_faults.h"
#include "stack/io/swslog_reader.h"
#include "stack/localization/pole_particle_filter.h"
#include "stack/localization/range_bearing_robot.h"
#include "stack/mapping/map_files.h"
#include "stack/localization/wheel_gyro_odometry.h"
#include "stack/perception/sweep_aggregation.h"
#include "stack/perception/sweep_pole_segmentation.h"

namespace sws::scenarios {

struct LocalizeConfig {
  localization::PoleParticleFilterConfig filter = localization::ChairFilterDefaults();  // a chair log's
  // A range-bearing log's; the log's sensor and odometry description sets its noise and reach.
  localization::PoleParticleFilterConfig range_bearing_filter = localization::RangeBearingFilterDefaults();
  perception::SweepPoleSegmentationConfig segmentation;
  // The odometry's gyro-bias follow while driving straight (WheelGyroOdometryConfig; the wheel
  // radius and track come from the log).
  double gyro_bias_time_constant_s = 30.0;
  // The start: the log's first ground-truth pose, with this spread of the initial particles.
  double initial_sigma_m = 0.3;
  double initial_sigma_rad = 0.05;
  // A localization failure: the position error above failure_error_m for failure_s
  // (docs/localization.md); the lost flag is scored against the failures.
  double failure_error_m = 0.5;
  double failure_s = 3.0;
  int reference_landmarks = 30;  // for the 1D error (paper section 6.2)
  double reference_match_radius_m = 0.5;  // a true pole's map landmark, for the 1D error
  std::vector<SensorFault> faults;        // injected into a chair log's streams (sensor_faults.h)
  // A range-bearing log's: how sightings find their landmarks (auto: by the ids the sensor read
  // when the log has any, by signature and geometry otherwise), and the estimator (the pole
  // particle filter, or the textbook EKF with known ids, the baseline).
  std::string association = "auto";
  std::string estimator = "particle_filter";

  template <class A>
  void Visit(A& a) {
    a("filter", filter);
    a("range_bearing_filter", range_bearing_filter);
    a("segmentation", segmentation);
    a("gyro_bias_time_constant_s", gyro_bias_time_constant_s, {0.0, 1e6});
    a("initial_sigma_m", initial_sigma_m, {0.0, 100.0});
    a("initial_sigma_rad", initial_sigma_rad, {0.0, 3.2});
    a("failure_error_m", failure_error_m, {0.01, 1000.0});
    a("failure_s", failure_s, {0.0, 1e6});
    a("reference_landmarks", reference_landmarks, {1, 100000});
    a("reference_match_radius_m", reference_match_radius_m, {0.01, 10.0});
    a("faults", faults);
    a("association", association, OneOf{{"auto", "ids", "geometry"}});
    a("estimator", estimator, OneOf{{"particle_filter", "ekf"}});
  }
};

struct LocalizeOptions {
  std::filesystem::path log_file;
  std::filesystem::path map_dir;  // landmarks.geojson inside (a map from `sws map build` or a world)
  std::optional<mapping::LandmarkMapFile> map;  // instead of map_dir's (a scenario's edited map)
  double landmark_fraction = 1.0;  // keep this share of the map's landmarks (seeded)
  uint64_t seed = 1;
  LocalizeConfig config;
  // A range-bearing log's sensor and odometry description instead of the one it carries
  // (`sws import range-bearing --sensor`; the defaults when it carries none).
  std::optional<localization::RangeBearingRobot> robot;
};

struct LocalizedPose {
  Time stamp;
  Rigid2d map_from_base;
  Eigen::Matrix3d covariance;
  localization::LocalizationHealth health;
};

struct LocalizeResult {
  std::vector<LocalizedPose> trajectory;  // one per filter update
  std::vector<Rigid2d> true_pose;          // the ground truth at each update (none without one)
  nlohmann::ordered_json metrics;          // the metrics.json keys (docs/localization.md)
  std::vector<double> one_d_errors_m;      // at each reference landmark, in the order passed
  int map_landmarks = 0, sweeps = 0;
  std::vector<localization::MapLandmark> used_landmarks;  // the map's landmarks the filter was given
  // A range-bearing log's: the sensor and odometry description used, and the association.
  nlohmann::ordered_json robot;
  std::string association;
};

// Throws InputError for a bad log, map or option (a map of another world, a fraction outside
// [0, 1], a log without the chair's streams).
LocalizeResult LocalizeRun(const LocalizeOptions& options, const std::function<void(double, double)>& progress = {});

// A range-bearing log's (`sws import range-bearing`): the landmarks it carries, exact (a radius
// not given becomes signature 0), and its sensor and odometry description (the defaults when it
// carries none). Throw InputError naming the log for malformed metadata.
mapping::LandmarkMapFile LogLandmarks(const io::LogReader& log);
localization::RangeBearingRobot LogRobot(const io::LogReader& log);

// The trajectory in the TUM format (timestamp x y z qx qy qz qw), readable by evo.
std::string TrajectoryTum(const std::vector<LocalizedPose>& trajectory);
// The landmarks a run was given (its dropout subset): id, x and y in the map frame (m).
std::string LandmarksCsv(const std::vector<localization::MapLandmark>& landmarks);
// One row per update: the pose, its spread and the localization health (docs/localization.md).
std::string HealthCsv(const std::vector<LocalizedPose>& trajectory);

}  // namespace sws::scenarios
