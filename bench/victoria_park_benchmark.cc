// Quality and speed benchmark of the EKF SLAM (stack/mapping/ekf_slam.h) on the Sydney Victoria
// Park set (../shared/datasets/victoria_park/SOURCE.md): no prior map, the ACFR tree detections
// and the Ute's bicycle odometry; the trajectory is scored against the jump-filtered GPS after a
// robust best-fit rigid alignment, beside dead reckoning on the same odometry.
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
#include <cstdlib>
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
#include "stack/localization/bicycle_model.h"
#include "stack/mapping/ekf_slam.h"

namespace {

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

// Weighted least-squares rigid transform gps_from_map minimising sum w |g - T p|^2.
Rigid2d FitRigid(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& g,
                 const std::vector<double>& w) {
  double wsum = 0;
  Eigen::Vector2d pc = Eigen::Vector2d::Zero(), gc = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < p.size(); ++i) {
    wsum += w[i];
    pc += w[i] * p[i];
    gc += w[i] * g[i];
  }
  pc /= wsum;
  gc /= wsum;
  double sxx = 0, sxy = 0;  // sum w (p x g) and w (p . g) of the centred points
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[i] - pc, b = g[i] - gc;
    sxx += w[i] * (a.x() * b.y() - a.y() * b.x());
    sxy += w[i] * a.dot(b);
  }
  const double theta = std::atan2(sxx, sxy);
  return Rigid2d(gc - Eigen::Rotation2Dd(theta) * pc, theta);
}

// Huber IRLS rigid alignment (delta in metres), started from least squares.
Rigid2d FitRigidRobust(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& g, double delta) {
  std::vector<double> w(p.size(), 1.0);
  Rigid2d t = FitRigid(p, g, w);
  for (int iteration = 0; iteration < 30; ++iteration) {
    for (size_t i = 0; i < p.size(); ++i) {
      const double r = (g[i] - t * p[i]).norm();
      w[i] = r <= delta ? 1.0 : delta / r;
    }
    t = FitRigid(p, g, w);
  }
  return t;
}

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

double Rms(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x * x;
  return v.empty() ? NAN : std::sqrt(s / v.size());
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

// The dead-reckoned rear-axle position with what the long-window test needs to bend it: the
// unwrapped heading theta, Theta = d(theta)/d(steering offset) accumulated over the run, and
// A = sum perp(dp) Theta, C = sum perp(dp) theta, where perp(v) = (-v_y, v_x). With them the
// first-order change of the motion from t0 to t under a steering offset delta or an encoder
// scale error epsilon is, for any t0 (see ShapeSensitivity):
//   delta:   (A(t) - A(t0)) - Theta(t0) perp(p(t) - p(t0))
//   epsilon: (p(t) - p(t0)) + (C(t) - C(t0)) - theta(t0) perp(p(t) - p(t0))
struct DrSample {
  Time t;
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double theta = 0.0, theta_per_steer = 0.0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), c = Eigen::Vector2d::Zero();
};

Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

DrSample DrAt(const std::vector<DrSample>& track, Time t) {
  auto it = std::upper_bound(track.begin(), track.end(), t, [](Time a, const DrSample& s) { return a < s.t; });
  if (it == track.begin()) return track.front();
  if (it == track.end()) return track.back();
  const DrSample& b = *it;
  const DrSample& a = *(it - 1);
  const double span = (b.t - a.t).seconds();
  const double f = span > 0 ? (t - a.t).seconds() / span : 0.0;
  DrSample out;
  out.t = t;
  out.p = a.p + f * (b.p - a.p);
  out.theta = a.theta + f * (b.theta - a.theta);
  out.theta_per_steer = a.theta_per_steer + f * (b.theta_per_steer - a.theta_per_steer);
  out.a = a.a + f * (b.a - a.a);
  out.c = a.c + f * (b.c - a.c);
  return out;
}

// Dead-reckoned motion from s0 to s (in the dead-reckoning frame) and its derivatives with
// respect to a steering offset and an encoder scale error.
struct Shape {
  Eigen::Vector2d q, d_steer, d_scale;
};
// The point is `point` in the body (rear-axle) frame, e.g. the antenna: its lever arm turns with
// the heading, so a heading perturbation phi(t) adds phi(t) perp(R(theta(t)) point).
Shape ShapeSensitivity(const DrSample& s0, const DrSample& s, const Eigen::Vector2d& point) {
  const Eigen::Vector2d q = s.p - s0.p;
  const Eigen::Vector2d lever = Eigen::Rotation2Dd(s.theta) * point;
  const Eigen::Vector2d lever0 = Eigen::Rotation2Dd(s0.theta) * point;
  return {q + lever - lever0,
          (s.a - s0.a) - s0.theta_per_steer * Perp(q) + (s.theta_per_steer - s0.theta_per_steer) * Perp(lever),
          q + (s.c - s0.c) - s0.theta * Perp(q) + (s.theta - s0.theta) * Perp(lever)};
}

// Fits g ~ R(alpha) (q + delta d_steer + epsilon d_scale) + t over the weighted points: the rigid
// transform in closed form, then (when `bend`) Gauss-Newton over all five parameters.
struct ShapeFit {
  Rigid2d gps_from_dr;
  double delta = 0.0, epsilon = 0.0;
  Eigen::Vector2d Apply(const Shape& s) const { return gps_from_dr * (s.q + delta * s.d_steer + epsilon * s.d_scale); }
};
ShapeFit FitShape(const std::vector<Shape>& shapes, const std::vector<Eigen::Vector2d>& g, const std::vector<double>& w,
                  bool bend, double fixed_delta = 0.0, double fixed_epsilon = 0.0) {
  std::vector<Eigen::Vector2d> q(shapes.size());
  for (size_t i = 0; i < shapes.size(); ++i) q[i] = shapes[i].q + fixed_delta * shapes[i].d_steer + fixed_epsilon * shapes[i].d_scale;
  ShapeFit fit;
  fit.gps_from_dr = FitRigid(q, g, w);
  fit.delta = fixed_delta;
  fit.epsilon = fixed_epsilon;
  if (!bend) return fit;
  Eigen::Matrix<double, 5, 1> x;
  x << fit.gps_from_dr.translation(), fit.gps_from_dr.rotation(), 0.0, 0.0;
  for (int iteration = 0; iteration < 4; ++iteration) {
    Eigen::Matrix<double, 5, 5> jtj = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> jtr = Eigen::Matrix<double, 5, 1>::Zero();
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(x(2)).toRotationMatrix();
    for (size_t i = 0; i < shapes.size(); ++i) {
      if (w[i] <= 0) continue;
      const Eigen::Vector2d body = shapes[i].q + x(3) * shapes[i].d_steer + x(4) * shapes[i].d_scale;
      const Eigen::Vector2d res = g[i] - (r * body + x.head<2>());
      Eigen::Matrix<double, 2, 5> j;
      j.leftCols<2>().setIdentity();
      j.col(2) = Perp(r * body);
      j.col(3) = r * shapes[i].d_steer;
      j.col(4) = r * shapes[i].d_scale;
      jtj += w[i] * j.transpose() * j;
      jtr += w[i] * j.transpose() * res;
    }
    jtj.diagonal() += Eigen::Matrix<double, 5, 1>(0, 0, 0, 1e-6, 1e-6);  // keeps a straight window solvable
    x += jtj.ldlt().solve(jtr);
  }
  fit.gps_from_dr = Rigid2d(x.head<2>(), x(2));
  fit.delta = x(3);
  fit.epsilon = x(4);
  return fit;
}

struct ConsensusConfig {
  double half_window_s = 100.0;  // the window: +-this about its centre
  double stride_s = 5.0;         // window centres; each fix is judged by the window centred nearest it
  double block_s = 10.0;         // hypotheses: the rigid fit of each block of this length in the window
  int block_min_fixes = 15;
  double threshold_m = 2.0;      // inlier distance to the consensus fit
  bool bend = true;              // fit the steering offset and the encoder scale too
  double fixed_delta = 0.0, fixed_epsilon = 0.0;  // when !bend: the calibration applied
};

// The long-window GPS consistency test: within each window, the dead-reckoned shape (bent by a
// steering offset and an encoder scale, the odometry's two calibration unknowns) is fitted to the
// fixes the jump filter kept by a deterministic MSAC: every block of block_s seconds gives a rigid
// hypothesis, each hypothesis is refined three times on its inliers, the one with the most inliers
// wins. A fix is kept when it lies within threshold_m of the winning fit of the window centred
// nearest to it. A slowly drifting GPS bias that the local jump filter cannot see is then a
// minority of the window that disagrees with the odometry's shape. Only GPS and odometry are used.
std::vector<bool> ConsensusFilter(const std::vector<sws::io::import::LocalFix>& gps, const std::vector<bool>& local_keep,
                                  const std::vector<DrSample>& dr, const Eigen::Vector2d& point,
                                  const ConsensusConfig& config) {
  std::vector<bool> keep(gps.size(), false);
  if (gps.empty()) return keep;
  std::vector<DrSample> at(gps.size());
  for (size_t i = 0; i < gps.size(); ++i) at[i] = DrAt(dr, gps[i].stamp);
  const double t_first = gps.front().stamp.seconds(), t_last = gps.back().stamp.seconds();
  const int windows = static_cast<int>(std::floor((t_last - t_first) / config.stride_s)) + 1;
  for (int wi = 0; wi < windows; ++wi) {
    const double centre = t_first + wi * config.stride_s;
    const DrSample s0 = DrAt(dr, Time::FromSeconds(centre));
    std::vector<size_t> index;
    std::vector<Shape> shapes;
    std::vector<Eigen::Vector2d> g;
    for (size_t i = 0; i < gps.size(); ++i) {
      const double t = gps[i].stamp.seconds();
      if (!local_keep[i] || std::abs(t - centre) > config.half_window_s) continue;
      index.push_back(i);
      shapes.push_back(ShapeSensitivity(s0, at[i], point));
      g.push_back(gps[i].east_north_m);
    }
    const size_t n = index.size();
    if (n < 2 * static_cast<size_t>(config.block_min_fixes)) continue;
    int best_inliers = -1;
    ShapeFit best;
    size_t b = 0;
    while (b < n) {
      size_t e = b;
      const double t_end = gps[index[b]].stamp.seconds() + config.block_s;
      while (e < n && gps[index[e]].stamp.seconds() < t_end) ++e;
      if (e - b >= static_cast<size_t>(config.block_min_fixes)) {
        std::vector<double> w(n, 0.0);
        std::fill(w.begin() + b, w.begin() + e, 1.0);
        ShapeFit fit = FitShape(shapes, g, w, false, config.bend ? 0.0 : config.fixed_delta, config.bend ? 0.0 : config.fixed_epsilon);
        int inliers = 0;
        for (int pass = 0; pass < 3; ++pass) {
          inliers = 0;
          for (size_t j = 0; j < n; ++j) {
            w[j] = (g[j] - fit.Apply(shapes[j])).norm() <= config.threshold_m ? 1.0 : 0.0;
            inliers += w[j] > 0;
          }
          if (inliers < config.block_min_fixes) break;
          fit = FitShape(shapes, g, w, config.bend, config.fixed_delta, config.fixed_epsilon);
        }
        inliers = 0;
        for (size_t j = 0; j < n; ++j) inliers += (g[j] - fit.Apply(shapes[j])).norm() <= config.threshold_m;
        if (inliers > best_inliers) {
          best_inliers = inliers;
          best = fit;
        }
      }
      b = e;
    }
    if (best_inliers < 0) continue;
    if (std::getenv("SWS_DEBUG_CONSENSUS")) std::fprintf(stderr, "win %.0f n %zu in %d delta %.6f eps %.5f\n", centre, n, best_inliers, best.delta, best.epsilon);
    for (size_t j = 0; j < n; ++j) {
      const double t = gps[index[j]].stamp.seconds();
      const int nearest = static_cast<int>(std::lround((t - t_first) / config.stride_s));
      if (nearest != wi) continue;
      keep[index[j]] = (g[j] - best.Apply(shapes[j])).norm() <= config.threshold_m;
    }
  }
  return keep;
}

struct Score {
  Rigid2d gps_from_map;
  std::vector<double> errors;  // per kept fix
  std::vector<Time> times;     // of each error
  // The errors outside [from, to] (s).
  std::vector<double> ErrorsOutside(double from_s, double to_s) const {
    std::vector<double> out;
    for (size_t i = 0; i < errors.size(); ++i) {
      if (times[i].seconds() < from_s || times[i].seconds() > to_s) out.push_back(errors[i]);
    }
    return out;
  }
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
    s.times.push_back(gps[i].stamp);
  }
  s.gps_from_map = FitRigidRobust(p, g, 1.0);
  for (size_t i = 0; i < p.size(); ++i) s.errors.push_back((g[i] - s.gps_from_map * p[i]).norm());
  return s;
}

void WriteTum(const std::filesystem::path& file, const std::vector<Stamped>& track, const Rigid2d& gps_from_map) {
  std::ofstream out(file);
  out << "# t_s x_m y_m z_m qx qy qz qw (GPS frame)\n";
  char line[256];
  for (const Stamped& s : track) {
    const Rigid2d p = gps_from_map * s.pose;
    std::snprintf(line, sizeof line, "%.6f %.4f %.4f 0 0 0 %.9f %.9f\n", s.t.seconds(), p.translation().x(),
                  p.translation().y(), std::sin(p.rotation() / 2), std::cos(p.rotation() / 2));
    out << line;
  }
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
  ConsensusConfig consensus;
  app.add_option("--consensus-window", consensus.half_window_s, "GPS consistency: half window (s)");
  app.add_option("--consensus-threshold", consensus.threshold_m, "GPS consistency: inlier distance (m)");
  app.add_option("--consensus-bend", consensus.bend, "GPS consistency: fit steering offset and encoder scale");
  app.add_option("--consensus-delta", consensus.fixed_delta, "");
  app.add_option("--consensus-eps", consensus.fixed_epsilon, "");
  bool jump_at_laser = true;
  double jump2_window_s = 0, jump2_threshold_m = 1.5, quarantine_s = 0, big_jump_m = 2.0;
  app.add_option("--quarantine", quarantine_s, "");
  app.add_option("--big-jump", big_jump_m, "");
  app.add_option("--jump2-window", jump2_window_s, "");
  app.add_option("--jump2-threshold", jump2_threshold_m, "");
  app.add_option("--jump-at-laser", jump_at_laser, "jump filter: test the laser point (else the rear axle)");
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
    std::vector<DrSample> dr_samples;
    dr_samples.reserve(odometry.size());
    dr_samples.push_back({now});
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
          DrSample next_sample = dr_samples.back();
          const Eigen::Vector2d dp = Eigen::Rotation2Dd(next_sample.theta) * inc.previous_from_current.translation();
          next_sample.t = end;
          next_sample.a += next_sample.theta_per_steer * Perp(dp);
          next_sample.c += next_sample.theta * Perp(dp);
          next_sample.p += dp;
          next_sample.theta += inc.previous_from_current.rotation();
          next_sample.theta_per_steer +=
              bicycle.InputJacobian(odometry[k].speed_mps, odometry[k].steering_rad, (end - now).seconds())(2, 1);
          dr_samples.push_back(next_sample);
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
    const Eigen::Vector2d jump_point = jump_at_laser ? scored_point : Eigen::Vector2d::Zero();
    std::vector<double> jump_residuals;
    const std::vector<bool> local_keep = JumpFilter(data.gps, dead_reckoning, jump_point, 5.0, 1.0, &jump_residuals);
    const int kept_local = static_cast<int>(std::count(local_keep.begin(), local_keep.end(), true));
    const auto filter_start = std::chrono::steady_clock::now();
    std::vector<bool> keep = consensus.half_window_s > 0 ? ConsensusFilter(data.gps, local_keep, dr_samples, scored_point, consensus) : local_keep;
    if (quarantine_s > 0) {
      std::vector<double> jumps;
      for (size_t i = 0; i < data.gps.size(); ++i) if (jump_residuals[i] > big_jump_m) jumps.push_back(data.gps[i].stamp.seconds());
      size_t j = 0;
      for (size_t i = 0; i < data.gps.size(); ++i) {
        const double t = data.gps[i].stamp.seconds();
        while (j < jumps.size() && jumps[j] < t - quarantine_s) ++j;
        if (j < jumps.size() && jumps[j] <= t + quarantine_s) keep[i] = false;
      }
      std::printf("  %zu big jumps\n", jumps.size());
    }
    if (jump2_window_s > 0) {
      const std::vector<bool> k2 = JumpFilter(data.gps, dead_reckoning, jump_point, jump2_window_s, jump2_threshold_m);
      for (size_t i = 0; i < keep.size(); ++i) keep[i] = keep[i] && k2[i];
    }
    const double filter_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - filter_start).count();
    const int kept = static_cast<int>(std::count(keep.begin(), keep.end(), true));
    {
      int in_failure = 0, in_failure_kept = 0;
      for (size_t i = 0; i < data.gps.size(); ++i) {
        const double t = data.gps[i].stamp.seconds();
        if (t >= kGpsFailureFromS && t <= kGpsFailureToS && local_keep[i]) {
          ++in_failure;
          in_failure_kept += keep[i];
        }
      }
      std::printf("  consensus filter: %d of %d locally kept fixes kept (%.2f s); in %.0f-%.0f s: %d of %d\n", kept,
                  kept_local, filter_s, kGpsFailureFromS, kGpsFailureToS, in_failure_kept, in_failure);
    }
    const Score slam = ScoreTrajectory(track, data.gps, keep, scored_point);
    const Score dr = ScoreTrajectory(dead_reckoning, data.gps, keep, scored_point);

    const sws::mapping::LandmarkMap landmarks = ekf.Landmarks();
    int seen_twice = 0;
    for (const auto& l : landmarks) seen_twice += l.observations >= 2;

    std::printf("Victoria Park EKF SLAM (no prior map): %zu odometry rows, %zu scans with trees, %zu GPS fixes\n",
                data.odometry.size(), data.trees.size(), data.gps.size());
    std::printf("  landmarks %zu (candidates pending %d); observations: %d updates, %d discarded, %d candidate sightings\n",
                landmarks.size(), ekf.CandidateCount(), total.updated, total.discarded, total.candidate);
    std::printf("  GPS: %d of %zu fixes kept by the jump filter (+-5 s dead-reckoning fit, 1.0 m)\n", kept, data.gps.size());
    std::printf("  SLAM  vs GPS (Huber-robust rigid fit): RMSE %.3f m, median %.3f m, p90 %.3f m, max %.3f m\n",
                Rms(slam.errors), Median(slam.errors), Percentile(slam.errors, 0.9),
                *std::max_element(slam.errors.begin(), slam.errors.end()));
    const std::vector<double> good = slam.ErrorsOutside(kGpsFailureFromS, kGpsFailureToS);
    std::printf("  SLAM  vs GPS without %.0f-%.0f s (GPS failure, SOURCE.md): RMSE %.3f m, median %.3f m, %zu fixes\n",
                kGpsFailureFromS, kGpsFailureToS, Rms(good), Median(good), good.size());
    std::printf("  dead reckoning vs GPS:                 RMSE %.3f m, median %.3f m\n", Rms(dr.errors), Median(dr.errors));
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
                      data.gps[i].east_north_m.x(), data.gps[i].east_north_m.y(), keep[i] ? 1 : 0, p.x(), p.y());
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
    j["rmse_m"] = Rms(slam.errors);
    j["median_m"] = Median(slam.errors);
    j["p90_m"] = Percentile(slam.errors, 0.9);
    j["max_m"] = *std::max_element(slam.errors.begin(), slam.errors.end());
    j["rmse_without_gps_failure_m"] = Rms(good);
    j["median_without_gps_failure_m"] = Median(good);
    j["gps_failure_excluded_s"] = {kGpsFailureFromS, kGpsFailureToS};
    j["dead_reckoning_rmse_m"] = Rms(dr.errors);
    j["dead_reckoning_median_m"] = Median(dr.errors);
    j["gps_fixes_kept"] = kept;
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
