#include "scenarios/range_bearing_calibration.h"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>

#include "scenarios/localize_run.h"
#include "stack/common/angle.h"
#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/common/planar_track.h"
#include "stack/common/statistics.h"
#include "stack/io/swslog_reader.h"
#include "stack/localization/pole_observation.h"
#include "stack/localization/velocity_motion_model.h"
#include "stack/msgs/pole_detections.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/velocity_command.h"

namespace sws::scenarios {

namespace {

using nlohmann::ordered_json;

// One window of odometry against the truth.
struct Window {
  double duration_s = 0.0;
  int steps = 0;
  double distance_m = 0.0, turned_rad = 0.0;           // reported: sum of v dt and w dt
  double mean_v2 = 0.0, mean_w2 = 0.0;                 // of the reported v and w over the window
  double true_distance_m = 0.0, true_turned_rad = 0.0;  // the truth's, along its mean heading
};

// The normal equations of y ~ a x1 + b x2: A'A and A'y.
struct NormalEquations {
  Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
  Eigen::Vector2d aty = Eigen::Vector2d::Zero();
  NormalEquations(const std::vector<double>& y, const std::vector<double>& x1, const std::vector<double>& x2) {
    for (size_t i = 0; i < y.size(); ++i) {
      const Eigen::Vector2d a(x1[i], x2[i]);
      ata += a * a.transpose();
      aty += a * y[i];
    }
  }
};

// a, b >= 0 minimizing sum (y - a x1 - b x2)^2.
Eigen::Vector2d NonNegativeLeastSquares(const std::vector<double>& y, const std::vector<double>& x1, const std::vector<double>& x2) {
  const auto residual = [&](const Eigen::Vector2d& p) {
    double s = 0.0;
    for (size_t i = 0; i < y.size(); ++i) s += std::pow(y[i] - p(0) * x1[i] - p(1) * x2[i], 2);
    return s;
  };
  const NormalEquations n(y, x1, x2);
  const Eigen::Matrix2d& ata = n.ata;
  const Eigen::Vector2d& aty = n.aty;
  std::vector<Eigen::Vector2d> candidates;
  if (std::abs(ata.determinant()) > 1e-300) candidates.push_back(ata.ldlt().solve(aty));
  candidates.push_back({ata(0, 0) > 0 ? std::max(0.0, aty(0) / ata(0, 0)) : 0.0, 0.0});
  candidates.push_back({0.0, ata(1, 1) > 0 ? std::max(0.0, aty(1) / ata(1, 1)) : 0.0});
  Eigen::Vector2d best(0.0, 0.0);
  for (const Eigen::Vector2d& c : candidates)
    if (c.minCoeff() >= 0.0 && residual(c) < residual(best)) best = c;
  return best;
}

// The values within 5 MAD (as a standard deviation) of their median.
std::vector<double> Inliers(const std::vector<double>& values) {
  const double median = Quantile(values, 0.5);
  std::vector<double> deviation;
  for (double v : values) deviation.push_back(std::abs(v - median));
  const double mad = 1.4826 * Quantile(deviation, 0.5);
  std::vector<double> kept;
  for (double v : values)
    if (std::abs(v - median) <= 5.0 * std::max(mad, 1e-9)) kept.push_back(v);
  return kept;
}

}  // namespace

CalibrationResult CalibrateRangeBearing(const CalibrationOptions& o) {
  const io::LogReader log(o.log_file);
  const std::string file = o.log_file.string();
  for (const char* s : {"odometry", "poles", "ground_truth"}) {
    if (!log.FindStream(s))
      throw InputError(fmt::format("{}: no '{}' stream: sws calibrate needs a range-bearing log with ground truth "
                                   "(sws import range-bearing --groundtruth)", file, s));
  }
  if (!(o.window_s > 0)) throw InputError(fmt::format("--window: {} s is not positive", o.window_s));
  const Time log_start = log.start_time();
  const Time from = o.from_s ? log_start + Duration::Seconds(*o.from_s) : log_start;
  const Time to = o.to_s ? log_start + Duration::Seconds(*o.to_s) : log.end_time();
  if (!(to > from)) throw InputError(fmt::format("--from/--to: an empty part of the log ({:.1f} .. {:.1f} s)",
                                                 (from - log_start).seconds(), (to - log_start).seconds()));
  PlanarTrack truth;
  for (const msgs::PoseStamped& p : log.Read<msgs::PoseStamped>("ground_truth"))
    truth.Add(p.stamp, Rigid2d(p.parent_from_child.translation().head<2>(), p.parent_from_child.Yaw()));
  const auto in_part = [&](Time t) { return t >= from && t <= to && t >= truth.front_time() && t <= truth.back_time(); };

  CalibrationResult result;
  localization::RangeBearingRobot& robot = result.robot;
  robot = o.start ? *o.start : LogRobot(log);

  // --- Odometry: windows of the reported (v, w), each held until the next sample.
  const std::vector<msgs::VelocityCommand> odometry = log.Read<msgs::VelocityCommand>("odometry");
  std::vector<double> periods;
  for (size_t i = 1; i < odometry.size(); ++i) periods.push_back((odometry[i].stamp - odometry[i - 1].stamp).seconds());
  if (periods.empty()) throw InputError(file + ": the odometry has fewer than two samples");
  const double period_s = Quantile(periods, 0.5);
  std::vector<Window> windows;
  Window w;
  Time window_start;
  for (size_t i = 0; i + 1 < odometry.size(); ++i) {
    const Time t0 = odometry[i].stamp, t1 = odometry[i + 1].stamp;
    if (!in_part(t0) || !in_part(t1)) {
      w = {};
      continue;
    }
    if (w.steps == 0) window_start = t0;
    const double dt = (t1 - t0).seconds();
    const double v = odometry[i].linear_mps, om = odometry[i].angular_radps;
    w.duration_s += dt, ++w.steps;
    w.distance_m += v * dt, w.turned_rad += om * dt;
    w.mean_v2 += v * v * dt, w.mean_w2 += om * om * dt;
    if (w.duration_s + 1e-9 >= o.window_s) {
      const Rigid2d moved = truth.At(window_start).inverse() * truth.At(t1);
      w.true_turned_rad = WrapAngle(moved.rotation());
      w.true_distance_m = moved.translation().dot(Eigen::Vector2d(std::cos(w.true_turned_rad / 2), std::sin(w.true_turned_rad / 2)));
      w.mean_v2 /= w.duration_s, w.mean_w2 /= w.duration_s;
      windows.push_back(w);
      w = {};
    }
  }
  // The scales: least squares on the distance (through zero) and on the heading (with a bias).
  double reported2 = 0.0, reported_true = 0.0;  // sum d^2 and sum d d_true over the windows
  std::vector<double> true_turned, turned, durations;
  int driving = 0, turning = 0;
  for (const Window& x : windows) {
    reported2 += x.distance_m * x.distance_m, reported_true += x.distance_m * x.true_distance_m;
    driving += std::abs(x.distance_m) > 0.05;
    turning += std::abs(x.turned_rad) > 0.05;
    true_turned.push_back(x.true_turned_rad), turned.push_back(x.turned_rad), durations.push_back(x.duration_s);
  }
  if (driving < 10 || turning < 10)
    throw InputError(fmt::format("{}: too little motion to fit the odometry: {} windows of {} s driving and {} turning "
                                 "(10 of each needed)", file, driving, o.window_s, turning));
  localization::OdometryErrorModel& odo = robot.odometry;
  odo.v_scale = reported_true / reported2;
  const NormalEquations heading(true_turned, turned, durations);
  const Eigen::Vector2d turn = heading.ata.ldlt().solve(heading.aty);
  odo.w_scale = turn(0);
  odo.w_bias_radps = turn(1);
  // The noise: each window's squared residual over n dt^2 (= duration period) against the mean
  // squared corrected v and w.
  std::vector<double> y_v, y_w, v2, w2;
  for (const Window& x : windows) {
    const double e_d = x.true_distance_m - odo.v_scale * x.distance_m;
    const double e_t = WrapAngle(x.true_turned_rad - odo.w_scale * x.turned_rad - odo.w_bias_radps * x.duration_s);
    const double scale = x.duration_s * period_s;
    y_v.push_back(e_d * e_d / scale);
    y_w.push_back(e_t * e_t / scale);
    v2.push_back(odo.v_scale * odo.v_scale * x.mean_v2);
    w2.push_back(odo.w_scale * odo.w_scale * x.mean_w2);
  }
  const Eigen::Vector2d av = NonNegativeLeastSquares(y_v, v2, w2), aw = NonNegativeLeastSquares(y_w, v2, w2);
  odo.noise.a1 = av(0), odo.noise.a2 = av(1), odo.noise.a3 = aw(0), odo.noise.a4 = aw(1);
  odo.noise.noise_period_s = period_s;

  // --- Sensor: sightings of known landmarks against the truth.
  std::map<int, Eigen::Vector2d> landmarks;
  for (const mapping::Landmark& l : LogLandmarks(log).landmarks) landmarks[l.id] = l.position_m;
  std::vector<double> e_range, e_bearing;
  double min_range = 1e300, max_range = 0.0, max_bearing = 0.0;
  int sightings = 0, other_ids = 0;
  const Rigid2d base_from_sensor = robot.sensor.BaseFromSensor();
  for (const msgs::PoleDetections& scan : log.Read<msgs::PoleDetections>("poles")) {
    if (!in_part(scan.stamp)) continue;
    const Rigid2d sensor = truth.At(scan.stamp) * base_from_sensor;
    for (const msgs::PoleDetection& d : scan.detections) {
      ++sightings;
      const auto it = landmarks.find(d.landmark_id);
      if (it == landmarks.end()) {
        other_ids += d.landmark_id >= 0;
        continue;
      }
      const localization::PredictedPole p = localization::PredictPole(sensor, {it->second.x(), it->second.y(), 0.0});
      // The limits are those of where the landmarks truly were when seen (the noisy sightings
      // spill past them by the noise).
      min_range = std::min(min_range, p.z(0)), max_range = std::max(max_range, p.z(0));
      max_bearing = std::max(max_bearing, std::abs(p.z(1)));
      e_range.push_back(d.range_m - p.z(0));
      e_bearing.push_back(WrapAngle(d.bearing_rad - p.z(1)));
    }
  }
  if (e_range.size() < 20)
    throw InputError(fmt::format("{}: {} sightings of landmarks with known ids in the part fitted; 20 needed to fit the sensor",
                                 file, e_range.size()));
  const std::vector<double> range_in = Inliers(e_range), bearing_in = Inliers(e_bearing);
  const double bearing_bias = Mean(bearing_in);
  localization::LandmarkSensorModel& sensor = robot.sensor;
  sensor.range_sigma_m = std::max(1e-4, RootMeanSquare(range_in));
  sensor.bearing_sigma_rad = std::max(1e-5, StandardDeviation(bearing_in));
  sensor.mount_yaw_rad = WrapAngle(sensor.mount_yaw_rad + bearing_bias);
  sensor.min_range_m = min_range;
  sensor.max_range_m = max_range;
  sensor.field_of_view_rad = std::min(2 * M_PI, 2 * max_bearing);
  robot.source = fmt::format("sws calibrate {} ({:.0f} .. {:.0f} s)", file, (from - log_start).seconds(), (to - log_start).seconds());

  result.report = {
      {"log", file},
      {"from_s", (from - log_start).seconds()},
      {"to_s", (to - log_start).seconds()},
      {"odometry", {{"windows", windows.size()}, {"window_s", o.window_s}, {"driving_windows", driving},
                    {"turning_windows", turning}, {"period_s", period_s}}},
      {"sensor", {{"sightings", sightings}, {"of_known_landmarks", e_range.size()}, {"of_other_ids", other_ids},
                  {"range_outliers", e_range.size() - range_in.size()}, {"bearing_outliers", e_bearing.size() - bearing_in.size()},
                  {"range_bias_m", Mean(range_in)}, {"bearing_bias_rad", bearing_bias}}},
      {"fitted", JsonArchive::ToJson(robot)}};
  return result;
}

}  // namespace sws::scenarios
