#include "scenarios/localize_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>

#include "scenarios/landmark_subset.h"
#include "scenarios/localization_score.h"
#include "stack/common/angle.h"
#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/common/planar_track.h"
#include "stack/common/random.h"
#include "stack/common/statistics.h"
#include "stack/io/swslog_reader.h"
#include "stack/io/tum_trajectory.h"
#include "stack/localization/ekf_localization.h"
#include "stack/mapping/map_files.h"
#include "stack/msgs/pose.h"
#include "worlds/world_generator.h"
#include "worlds/world_spec.h"

namespace sws::scenarios {

namespace {

using nlohmann::ordered_json;

Rigid3d Lift(const Rigid2d& p) { return Rigid3d::FromRollPitchYaw({p.translation().x(), p.translation().y(), 0.0}, 0, 0, p.rotation()); }

GeoOrigin LogOrigin(const io::LogReader& log) {
  const std::string file = log.path().string();
  const std::optional<std::string> text = log.Metadata("map_origin");
  if (!text) throw InputError(file + ": metadata has no 'map_origin' (the map frame's geographic origin)");
  try {
    const auto j = nlohmann::json::parse(*text);
    return {j.at("latitude_deg").get<double>(), j.at("longitude_deg").get<double>(), j.value("altitude_m", 0.0)};
  } catch (const std::exception& e) {
    throw InputError(file + ": metadata 'map_origin' is not {latitude_deg, longitude_deg}: " + e.what());
  }
}

Rigid3d LidarMount(const io::LogReader& log, const std::string& stream) {
  const std::string file = log.path().string();
  try {
    const auto j = nlohmann::json::parse(log.Metadata("sensor_configs").value_or("{}")).at(stream).at("mount");
    const auto xyz = j.at("xyz_m").get<std::vector<double>>();
    const auto rpy = j.value("rpy_rad", std::vector<double>{0, 0, 0});
    if (xyz.size() != 3 || rpy.size() != 3) throw std::runtime_error("xyz_m and rpy_rad need three numbers");
    return Rigid3d::FromRollPitchYaw({xyz[0], xyz[1], xyz[2]}, rpy[0], rpy[1], rpy[2]);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: sensor_configs has no usable mount for '{}': {}", file, stream, e.what()));
  }
}

localization::WheelGyroOdometryConfig OdometryConfig(const io::LogReader& log) {
  localization::WheelGyroOdometryConfig c;
  try {
    const auto base = nlohmann::json::parse(log.Metadata("sensor_configs").value_or("{}")).at("base");
    c.wheel_radius_m = base.at("wheel_radius_m").get<double>();
    c.track_width_m = base.at("track_width_m").get<double>();
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: sensor_configs has no base wheel_radius_m / track_width_m: {}", log.path().string(), e.what()));
  }
  return c;
}

using UpdateFn = std::function<void(const std::vector<localization::PoleMeasurement>&, const Rigid2d&, Time)>;

// The chair's sensors (sections 5.1-5.3): gyrodometry from the encoders and the IMU, the nodding
// lidar's sweeps registered on it, the poles segmented in each sweep, handed to `update` at the
// odometry's latest time.
void RunChairLog(const io::LogReader& log, const LocalizeOptions& o, SensorFaults& faults, localization::PoleParticleFilter& filter,
                 const std::function<Rigid2d(Time)>& start_pose, const Eigen::Matrix3d& start_covariance,
                 const UpdateFn& update, LocalizeResult* r, const std::function<void(double, double)>& progress) {
  localization::WheelGyroOdometryConfig odometry_config = OdometryConfig(log);
  odometry_config.moving_bias_time_constant_s = o.config.gyro_bias_time_constant_s;
  localization::WheelGyroOdometry odometry(odometry_config);
  PlanarTrack odom;
  const Rigid3d base_from_lidar = LidarMount(log, "lidar_nodding");
  perception::SweepAggregator aggregator(base_from_lidar, [&](Time t) { return Lift(odom.At(t)); });
  const Eigen::Vector2d lidar_xy = base_from_lidar.translation().head<2>();
  bool started = false;
  std::deque<msgs::LaserScan> scans;  // waiting for the odometry to reach their last beam
  const auto handle_sweep = [&](const msgs::PointCloud& sweep, Time now) {
    ++r->sweeps;
    std::vector<localization::PoleMeasurement> z;
    for (const perception::SweepPole& p : perception::SegmentSweepPoles(sweep.points_m, lidar_xy, o.config.segmentation))
      z.push_back(p.z);
    // The sweep is in the base frame at its end; the filter is at `now`.
    update(z, odom.At(now).inverse() * odom.At(sweep.stamp), now);
  };
  const Time start = log.start_time(), end = log.end_time();
  io::LogCursor cursor = log.Merge({"imu", "wheel_ticks", "servo", "lidar_nodding"});
  int64_t count = 0;
  while (std::optional<io::LogRecord> rec = cursor.Next()) {
    if (auto* imu = std::get_if<msgs::Imu>(&rec->message)) {
      faults.Apply(*imu);
      odometry.AddImu(*imu);
    } else if (const auto* servo = std::get_if<msgs::ServoAngle>(&rec->message)) {
      aggregator.AddServo(*servo);
    } else if (const auto* scan = std::get_if<msgs::LaserScan>(&rec->message)) {
      if (started && faults.Keep(*scan)) scans.push_back(*scan);
    } else if (auto* ticks = std::get_if<msgs::WheelTicks>(&rec->message)) {
      faults.Apply(*ticks);
      const std::optional<localization::OdometryStep> step = odometry.AddTicks(*ticks);
      odom.Add(ticks->stamp, odometry.pose());
      if (!started) {
        filter.Initialize(start_pose(ticks->stamp), start_covariance);
        started = true;
        continue;
      }
      if (step) filter.Predict(step->v_mps, step->omega_radps, (step->to - step->from).seconds(), step->slipping);
      while (!scans.empty() && scans.front().BeamTime(scans.front().size() - 1) <= ticks->stamp) {
        for (const msgs::PointCloud& sweep : aggregator.AddScan(scans.front())) handle_sweep(sweep, ticks->stamp);
        scans.pop_front();
      }
      if (progress && ++count % 500 == 0) progress((ticks->stamp - start).seconds(), (end - start).seconds());
    }
  }
}

// What estimates the pose on a range-bearing log: the particle filter or the EKF baseline.
struct RangeBearingEstimator {
  std::function<void(const Rigid2d&, const Eigen::Matrix3d&)> initialize;
  std::function<void(double v_mps, double w_radps, double dt_s)> predict;
  std::function<void(const std::vector<localization::PoleMeasurement>&, const std::vector<int>& ids, Time)> update;
};

// Whether sightings find their landmarks by the ids the sensor read: asked for, or (auto) when the
// log has any id.
bool UseIds(const io::LogReader& log, const LocalizeConfig& config) {
  if (config.association != "auto") return config.association == "ids";
  for (const msgs::PoleDetections& scan : log.Read<msgs::PoleDetections>("poles"))
    for (const msgs::PoleDetection& d : scan.detections)
      if (d.landmark_id >= 0) return true;
  return false;
}

// A range-bearing log (`sws import range-bearing`): the odometry's (v, w), corrected by the
// description's scale and bias, holds until the next sample; each time with sightings is one
// update, from the sensor at its mount.
void RunRangeBearingLog(const io::LogReader& log, const localization::OdometryErrorModel& odometry,
                        const RangeBearingEstimator& estimator, const std::function<Rigid2d(Time)>& start_pose,
                        const Eigen::Matrix3d& start_covariance, LocalizeResult* r,
                        const std::function<void(double, double)>& progress) {
  const Time start = log.start_time(), end = log.end_time();
  io::LogCursor cursor = log.Merge({"odometry", "poles"});
  std::optional<msgs::VelocityCommand> control;
  Time at;
  bool started = false;
  int64_t count = 0;
  std::vector<localization::PoleMeasurement> z;
  std::vector<int> ids;
  while (std::optional<io::LogRecord> rec = cursor.Next()) {
    const Time t = io::StampOf(rec->message);
    if (!started) {
      estimator.initialize(start_pose(t), start_covariance);
      started = true;
      at = t;
    }
    if (control && t > at)
      estimator.predict(odometry.Speed(control->linear_mps), odometry.TurnRate(control->angular_radps), (t - at).seconds());
    at = std::max(at, t);
    if (const auto* c = std::get_if<msgs::VelocityCommand>(&rec->message)) control = *c;
    if (const auto* poles = std::get_if<msgs::PoleDetections>(&rec->message)) {
      ++r->sweeps;
      z.clear();
      ids.clear();
      for (const msgs::PoleDetection& d : poles->detections) {
        z.push_back({d.range_m, d.bearing_rad, d.radius_m >= 0 ? d.radius_m : 0.0});
        ids.push_back(d.landmark_id);
      }
      estimator.update(z, ids, t);
    }
    if (progress && ++count % 500 == 0) progress((t - start).seconds(), (end - start).seconds());
  }
}

// The true poles of the log's world, regenerated from the spec and seed a simulated log records;
// empty for a log without them (a real recording).
std::vector<Eigen::Vector2d> TruePoles(const io::LogReader& log) {
  const std::optional<std::string> spec = log.Metadata("world_spec");
  const std::optional<std::string> seed = log.Metadata("world_seed");
  if (!spec || !seed) return {};
  const worlds::World world = worlds::GenerateWorld(worlds::ParseWorldSpec(*spec, log.path().string() + ":world_spec"),
                                                    std::stoull(*seed));
  std::vector<Eigen::Vector2d> poles;
  for (const worlds::Pole& p : world.poles) poles.push_back(p.position);
  return poles;
}

// The seeds that made the log: its world's and its recording's (sensor noise, the driver), beside
// the localization's own "seed".
void AddSeeds(const io::LogReader& log, const mapping::MapIdentity& world, ordered_json* metrics) {
  (*metrics)["world_seed"] = world.world_seed ? ordered_json(*world.world_seed) : ordered_json(nullptr);
  const std::optional<std::string> drive_seed = log.Metadata("seed");
  (*metrics)["drive_seed"] = drive_seed ? ordered_json(std::stoull(*drive_seed)) : ordered_json(nullptr);
}

// The particle filter's size: a range-bearing run's or a chair run's (0 for the EKF).
int Particles(const LocalizeResult& r, const LocalizeConfig& config) {
  if (r.association.empty()) return config.filter.particles;
  return config.estimator == "ekf" ? 0 : config.range_bearing_filter.particles;
}

// A range-bearing run's estimator, association and the description it ran with.
void AddRangeBearing(const LocalizeResult& r, const LocalizeConfig& config, ordered_json* metrics) {
  if (r.association.empty()) return;
  (*metrics)["estimator"] = config.estimator;
  (*metrics)["association"] = r.association;
  (*metrics)["range_bearing_robot"] = r.robot;
}

}  // namespace

// The landmarks a range-bearing log carries in its metadata (`sws import range-bearing`), exact;
// a radius of -1 (not given) becomes signature 0.
mapping::LandmarkMapFile LogLandmarks(const io::LogReader& log) {
  mapping::LandmarkMapFile map;
  map.origin = LogOrigin(log);
  try {
    for (const auto& j : nlohmann::json::parse(log.Metadata("landmarks").value_or("[]"))) {
      mapping::Landmark l;
      l.id = j.at("id").get<int>();
      l.position_m = {j.at("x_m").get<double>(), j.at("y_m").get<double>()};
      l.covariance_m2.setZero();
      l.signature_m = std::max(0.0, j.value("radius_m", -1.0));
      l.signature_sigma_m = 0.0;
      map.landmarks.push_back(l);
    }
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: metadata 'landmarks' is not a list of {{id, x_m, y_m, radius_m}}: {}", log.path().string(), e.what()));
  }
  if (map.landmarks.empty()) throw InputError(log.path().string() + ": metadata has no landmarks; give --map");
  return map;
}

// The description a range-bearing log carries (`sws import range-bearing --sensor`), or the
// defaults.
localization::RangeBearingRobot LogRobot(const io::LogReader& log) {
  localization::RangeBearingRobot robot;
  if (const std::optional<std::string> text = log.Metadata("range_bearing_robot"))
    ConfigReader::Parse(*text, log.path().string() + ": metadata range_bearing_robot").ReadInto(robot);
  return robot;
}

std::string TrajectoryTum(const std::vector<LocalizedPose>& trajectory) {
  std::vector<io::StampedPose> poses;
  for (const LocalizedPose& p : trajectory) poses.push_back(io::Planar(p.stamp, p.map_from_base));
  return io::TumTrajectory(poses, "map_from_base, sws localize");
}

// One row per filter update: the pose, its spread and the localization health
// (docs/localization.md), for a spreadsheet, sqlite3 or pandas.
std::string HealthCsv(const std::vector<LocalizedPose>& trajectory) {
  std::string out =
      "t_s,x_m,y_m,yaw_rad,sigma_x_m,sigma_y_m,sigma_yaw_rad,observations,associated,expected,associated_fraction,"
      "seen_fraction,mean_nis,spread_m,effective_particles,recoveries,alignments,lost\n";
  for (const LocalizedPose& p : trajectory) {
    const localization::LocalizationHealth& h = p.health;
    out += fmt::format("{:.3f},{:.4f},{:.4f},{:.5f},{:.4f},{:.4f},{:.5f},{},{},{},{:.3f},{:.3f},{:.3f},{:.4f},{:.1f},{},{},{}\n", p.stamp.seconds(),
                       p.map_from_base.translation().x(), p.map_from_base.translation().y(), p.map_from_base.rotation(),
                       std::sqrt(p.covariance(0, 0)), std::sqrt(p.covariance(1, 1)), std::sqrt(p.covariance(2, 2)),
                       h.observations, h.associated, h.expected, h.associated_fraction, h.seen_fraction, h.mean_nis, h.spread_m,
                       h.effective_particles, h.recoveries, h.alignments, h.lost ? 1 : 0);
  }
  return out;
}

std::string LandmarksCsv(const std::vector<localization::MapLandmark>& landmarks) {
  std::string out = "id,x_m,y_m\n";
  for (const localization::MapLandmark& l : landmarks) out += fmt::format("{},{:.3f},{:.3f}\n", l.id, l.mean.x(), l.mean.y());
  return out;
}

LocalizeResult LocalizeRun(const LocalizeOptions& o, const std::function<void(double, double)>& progress) {
  if (!(o.landmark_fraction >= 0.0 && o.landmark_fraction <= 1.0))
    throw InputError(fmt::format("--landmark-fraction: {} is not within [0, 1]", o.landmark_fraction));
  const io::LogReader log(o.log_file);
  const std::string file = o.log_file.string();
  // A chair log (`sws sim record --robot wheelchair`) or a range-bearing one (`sws import range-bearing`).
  const bool range_bearing = log.FindStream("poles") && log.FindStream("odometry");
  for (const char* s : range_bearing ? std::vector<const char*>{"odometry", "poles"}
                                     : std::vector<const char*>{"wheel_ticks", "imu", "servo", "lidar_nodding", "ground_truth"}) {
    const io::StreamInfo& info = log.Stream(s);  // throws naming the missing stream
    if (info.count == 0) throw InputError(fmt::format("{}: stream '{}' is empty", file, s));
  }
  if (range_bearing && !o.config.faults.empty())
    throw InputError(fmt::format("{}: faults act on a chair log's sensor streams; this is a range-bearing log", file));
  SensorFaults faults(o.config.faults, log.start_time());  // throws naming a bad fault before any work

  // The map, checked against the log's world, thinned to the landmark fraction.
  std::string map_file;
  mapping::LandmarkMapFile map;
  if (o.map) {
    map_file = o.map_dir.string();
    map = *o.map;
  } else if (!o.map_dir.empty()) {
    map_file = (o.map_dir / "landmarks.geojson").string();
    map = mapping::ReadLandmarkMapGeoJson(map_file);
  } else if (range_bearing) {
    map_file = file + ": metadata landmarks";
    map = LogLandmarks(log);
  } else {
    throw InputError("--map: a chair log needs a map folder (landmarks.geojson)");
  }
  const mapping::MapIdentity log_world = mapping::WorldOfLog(log);
  mapping::CheckSameWorld(map.identity, map_file, log_world, file);
  const GeoOrigin origin = LogOrigin(log);
  if (std::abs(map.origin.latitude_deg - origin.latitude_deg) > 1e-7 ||
      std::abs(map.origin.longitude_deg - origin.longitude_deg) > 1e-7)
    throw InputError(fmt::format("{}: the map's origin ({:.7f}, {:.7f}) is not the log's ({:.7f}, {:.7f}): a map of another world",
                                 map_file, map.origin.latitude_deg, map.origin.longitude_deg, origin.latitude_deg,
                                 origin.longitude_deg));
  std::vector<localization::MapLandmark> landmarks;
  for (const mapping::Landmark& l : map.landmarks) {
    localization::MapLandmark m;
    m.id = l.id;
    m.mean << l.position_m, l.signature_m;
    m.covariance.setZero();
    m.covariance.topLeftCorner<2, 2>() = l.covariance_m2;
    m.covariance(2, 2) = l.signature_sigma_m * l.signature_sigma_m;
    landmarks.push_back(m);
  }
  // The world's poles: they name the landmarks of the dropout subset, and score the run.
  std::vector<Eigen::Vector2d> true_poles = TruePoles(log);
  const std::vector<localization::MapLandmark> reference = landmarks;  // every landmark, for the 1D error
  {
    std::vector<Eigen::Vector2d> positions;
    for (const localization::MapLandmark& l : reference) positions.push_back(l.mean.head<2>());
    landmarks.clear();
    for (size_t i : LandmarkSubset(positions, true_poles, o.landmark_fraction, o.seed)) landmarks.push_back(reference[i]);
  }
  const localization::LandmarkGrid grid(landmarks);

  // Ground truth: the start, and the score.
  PlanarTrack truth;
  if (log.FindStream("ground_truth"))
    for (const msgs::PoseStamped& p : log.Read<msgs::PoseStamped>("ground_truth"))
      truth.Add(p.stamp, Rigid2d(p.parent_from_child.translation().head<2>(), p.parent_from_child.Yaw()));
  const auto start_pose = [&](Time t) { return truth.empty() ? Rigid2d() : truth.At(t); };
  const Eigen::Matrix3d start_covariance = Eigen::Vector3d(o.config.initial_sigma_m * o.config.initial_sigma_m,
                                                           o.config.initial_sigma_m * o.config.initial_sigma_m,
                                                           o.config.initial_sigma_rad * o.config.initial_sigma_rad)
                                               .asDiagonal();
  LocalizeResult r;
  r.map_landmarks = static_cast<int>(map.landmarks.size());
  r.used_landmarks = landmarks;
  std::vector<double> update_ms;

  if (range_bearing) {
    const localization::RangeBearingRobot robot = o.robot ? *o.robot : LogRobot(log);
    const bool by_ids = UseIds(log, o.config);
    r.robot = JsonArchive::ToJson(robot);
    r.association = by_ids ? "ids" : "geometry";
    const Rigid2d base_from_sensor = robot.sensor.BaseFromSensor();
    RangeBearingEstimator estimator;
    std::optional<localization::PoleParticleFilter> pf;
    std::optional<localization::EkfLocalization> ekf;
    if (o.config.estimator == "ekf") {
      if (!by_ids) throw InputError(file + ": the EKF baseline needs the ids the sensor read, and the log has none");
      ekf.emplace(landmarks, robot.odometry.noise, robot.sensor.range_sigma_m, robot.sensor.bearing_sigma_rad);
      estimator.initialize = [&](const Rigid2d& p, const Eigen::Matrix3d& c) { ekf->Initialize(p, c); };
      estimator.predict = [&](double v, double w, double dt) { ekf->Predict(v, w, dt); };
      estimator.update = [&](const std::vector<localization::PoleMeasurement>& z, const std::vector<int>& ids, Time now) {
        const auto t0 = std::chrono::steady_clock::now();
        localization::LocalizationHealth h;
        h.observations = static_cast<int>(z.size());
        h.associated = ekf->Update(z, base_from_sensor, ids);
        update_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        r.trajectory.push_back({now, ekf->pose(), ekf->covariance(), h});
      };
    } else {
      pf.emplace(grid, localization::FilterConfigFor(robot, o.config.range_bearing_filter), RandomStream(o.seed, "particle_filter"));
      estimator.initialize = [&](const Rigid2d& p, const Eigen::Matrix3d& c) { pf->Initialize(p, c); };
      estimator.predict = [&](double v, double w, double dt) { pf->Predict(v, w, dt); };
      estimator.update = [&](const std::vector<localization::PoleMeasurement>& z, const std::vector<int>& ids, Time now) {
        const auto t0 = std::chrono::steady_clock::now();
        pf->Update(z, base_from_sensor, by_ids ? ids : std::vector<int>{});
        update_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        r.trajectory.push_back({now, pf->MeanPose(), pf->PoseCovariance(), pf->health()});
      };
    }
    RunRangeBearingLog(log, robot.odometry, estimator, [&](Time t) { return start_pose(t); }, start_covariance, &r, progress);
  } else {
    if (o.robot) throw InputError(file + ": a sensor description is for a range-bearing log; this is a chair log");
    localization::PoleParticleFilter filter(grid, o.config.filter, RandomStream(o.seed, "particle_filter"));
    const auto update = [&](const std::vector<localization::PoleMeasurement>& z, const Rigid2d& base_from_sensor, Time now) {
      const auto t0 = std::chrono::steady_clock::now();
      filter.Update(z, base_from_sensor);
      update_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
      r.trajectory.push_back({now, filter.MeanPose(), filter.PoseCovariance(), filter.health()});
    };
    RunChairLog(log, o, faults, filter, start_pose, start_covariance, update, &r, progress);
  }
  if (r.trajectory.empty()) throw InputError(file + ": no observation could be localized (no servo readings or scans?)");
  double ms_sum = 0;
  for (double m : update_ms) ms_sum += m;
  const double update_ms_mean = ms_sum / static_cast<double>(update_ms.size());
  if (truth.empty()) {
    // Nothing to score against: the run and its costs only.
    r.metrics = {{"update_ms_mean", update_ms_mean}, {"update_ms_p99", Quantile(update_ms, 0.99)},
                 {"updates", update_ms.size()},      {"map_landmarks", r.map_landmarks},
                 {"used_landmarks", r.used_landmarks.size()}, {"landmark_fraction", o.landmark_fraction},
                 {"particles", Particles(r, o.config)}, {"seed", o.seed}, {"ground_truth", false}};
    AddSeeds(log, log_world, &r.metrics);
    AddRangeBearing(r, o.config, &r.metrics);
    return r;
  }

  // Scores (docs/localization.md), against the true pose at each update and the true poles (the
  // world's; the map's own landmarks when the log has no world).
  if (true_poles.empty())
    for (const localization::MapLandmark& l : reference) true_poles.push_back(l.mean.head<2>());
  const TrajectoryScore score = ScoreTrajectory(r.trajectory, truth, true_poles, reference, o.config);
  const std::vector<double>& errors = score.errors;
  const std::vector<double>& heading = score.heading;
  const std::vector<double>& one_d = score.one_d_errors_m;
  r.one_d_errors_m = one_d;
  r.true_pose = score.true_pose;

  r.metrics = {{"rmse_m", RootMeanSquare(errors)},
               {"median_1d_error_m", one_d.empty() ? 0.0 : Quantile(one_d, 0.5)},
               {"p95_1d_error_m", one_d.empty() ? 0.0 : Quantile(one_d, 0.95)},
               {"max_1d_error_m", one_d.empty() ? 0.0 : *std::max_element(one_d.begin(), one_d.end())},
               {"reference_landmarks", one_d.size()},
               {"median_error_m", Quantile(errors, 0.5)},
               {"p95_error_m", Quantile(errors, 0.95)},
               {"max_error_m", *std::max_element(errors.begin(), errors.end())},
               {"heading_rmse_rad", RootMeanSquare(heading)},
               {"lost_events", score.lost_events},
               {"recoveries", r.trajectory.back().health.recoveries},
               {"localization_failures", score.failures},
               {"failures_flagged_lost", score.failures_flagged},
               {"lost_s", score.lost_s},
               {"lost_while_accurate_s", score.lost_while_accurate_s},
               {"update_ms_mean", update_ms_mean},
               {"update_ms_p99", Quantile(update_ms, 0.99)},
               {"updates", update_ms.size()},
               {"duration_s", (r.trajectory.back().stamp - r.trajectory.front().stamp).seconds()},
               {"sweeps", r.sweeps},
               {"map_landmarks", r.map_landmarks},
               {"used_landmarks", r.used_landmarks.size()},
               {"landmark_fraction", o.landmark_fraction},
               {"particles", Particles(r, o.config)},
               {"seed", o.seed}};
  AddSeeds(log, log_world, &r.metrics);
  AddRangeBearing(r, o.config, &r.metrics);
  return r;
}

}  // namespace sws::scenarios
