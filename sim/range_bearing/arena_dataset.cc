#include "sim/range_bearing/arena_dataset.h"

#include <fmt/format.h>

#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/config.h"
#include "stack/common/error.h"
#include "stack/common/random.h"
#include "stack/io/output_files.h"
#include "stack/localization/velocity_motion_model.h"

namespace sws::sim {

namespace fs = std::filesystem;

namespace {

// A goal-seeking drive: turn in place towards a random goal, drive to it with a gentle heading
// correction, stop a while, repeat. It steers by the true pose (as an operator watching it would)
// and commands (v, w): what the odometry reports.
class GoalDriver {
 public:
  GoalDriver(const ArenaDatasetSpec& spec, RandomStream random) : spec_(spec), random_(std::move(random)) { NewGoal(); }

  // The command for the next period from the true pose.
  std::pair<double, double> Command(const Rigid2d& pose, double dt_s) {
    const Eigen::Vector2d to_goal = goal_ - pose.translation();
    const double heading_error = WrapAngle(std::atan2(to_goal.y(), to_goal.x()) - pose.rotation());
    switch (phase_) {
      case Phase::kTurn:
        if (std::abs(heading_error) < 0.05) phase_ = Phase::kDrive;
        else return {0.0, std::copysign(spec_.turn_rate_radps, heading_error)};
        [[fallthrough]];
      case Phase::kDrive:
        if (to_goal.norm() < 0.2) {
          phase_ = Phase::kStop;
          stop_left_s_ = random_.Uniform(0.0, spec_.max_stop_s);
          return {0.0, 0.0};
        }
        return {spec_.speed_mps, std::clamp(0.8 * heading_error, -0.3, 0.3)};
      case Phase::kStop:
        stop_left_s_ -= dt_s;
        if (stop_left_s_ <= 0.0) NewGoal();
        return {0.0, 0.0};
    }
    return {0.0, 0.0};
  }

 private:
  enum class Phase { kTurn, kDrive, kStop };
  void NewGoal() {
    const double margin = 0.6;
    goal_ = {random_.Uniform(margin, spec_.arena_x_m - margin), random_.Uniform(margin, spec_.arena_y_m - margin)};
    phase_ = Phase::kTurn;
  }
  const ArenaDatasetSpec& spec_;
  RandomStream random_;
  Eigen::Vector2d goal_;
  Phase phase_ = Phase::kTurn;
  double stop_left_s_ = 0.0;
};

}  // namespace

ArenaDataset GenerateArenaDataset(const ArenaDatasetSpec& spec) {
  if (spec.robot < 1 || spec.robot > spec.robots)
    throw InputError(fmt::format("--robot: {} is not one of the dataset's robots 1..{}", spec.robot, spec.robots));
  if (!(spec.duration_s > 0)) throw InputError(fmt::format("--duration: {} s is not positive", spec.duration_s));
  const RandomStream dataset(spec.seed, "arena_dataset");
  ArenaDataset d;

  // Landmarks: ids after the robots', at least min_spacing apart, away from the walls.
  RandomStream layout = dataset.Derive("landmarks");
  for (int tries = 0; static_cast<int>(d.landmarks.size()) < spec.landmarks; ++tries) {
    SWS_CHECK(tries < 100000, "the arena has no room for the landmarks");
    const Eigen::Vector2d p(layout.Uniform(0.3, spec.arena_x_m - 0.3), layout.Uniform(0.3, spec.arena_y_m - 0.3));
    bool free = true;
    for (const auto& l : d.landmarks) free = free && (p - Eigen::Vector2d(l.x_m, l.y_m)).norm() >= spec.landmark_min_spacing_m;
    if (free) d.landmarks.push_back({spec.robots + 1 + static_cast<int>(d.landmarks.size()), p.x(), p.y()});
  }

  // Each robot's odometry errors, drawn for all so that robot k's do not depend on how many drive.
  std::vector<double> v_scale, w_scale;
  RandomStream errors = dataset.Derive("odometry_errors");
  for (int k = 0; k < spec.robots; ++k) {
    v_scale.push_back(1.0 + errors.Uniform(-spec.speed_error_max, spec.speed_error_max));
    const double e = errors.Uniform(spec.turn_rate_error_min, spec.turn_rate_error_max);
    w_scale.push_back(1.0 + (errors.Bernoulli(0.5) ? e : -e));
  }
  d.robot.sensor = spec.sensor;
  d.robot.odometry.v_scale = v_scale[static_cast<size_t>(spec.robot - 1)];
  d.robot.odometry.w_scale = w_scale[static_cast<size_t>(spec.robot - 1)];
  d.robot.odometry.noise = spec.odometry_noise;
  d.robot.odometry.noise.noise_period_s = 1.0 / spec.odometry_rate_hz;  // the noise is per odometry step
  d.robot.source = fmt::format("truth: sws sim range-bearing --seed {} --robot {}", spec.seed, spec.robot);

  // Every robot drives; the others are what the camera may read an id off that is no landmark.
  const double dt = 1.0 / spec.odometry_rate_hz;
  const localization::VelocityMotionModel noise(spec.odometry_noise);
  std::vector<GoalDriver> drivers;
  std::vector<Rigid2d> poses;
  std::vector<Eigen::Vector2d> velocity(static_cast<size_t>(spec.robots), Eigen::Vector2d::Zero());  // true (v, w) before noise
  RandomStream start = dataset.Derive("starts");
  for (int k = 0; k < spec.robots; ++k) {
    drivers.emplace_back(spec, dataset.Derive(fmt::format("drive_{}", k + 1)));
    poses.emplace_back(Eigen::Vector2d(start.Uniform(1.0, spec.arena_x_m - 1.0), start.Uniform(1.0, spec.arena_y_m - 1.0)),
                       start.Uniform(-M_PI, M_PI));
  }
  RandomStream motion = dataset.Derive(fmt::format("motion_{}", spec.robot));
  RandomStream camera = dataset.Derive(fmt::format("camera_{}", spec.robot));
  RandomStream blackouts = dataset.Derive(fmt::format("blackouts_{}", spec.robot));
  const size_t self = static_cast<size_t>(spec.robot - 1);
  double next_blackout = -spec.blackout_every_s * std::log(1.0 - blackouts.Uniform());
  double blackout_end = -1.0;
  const int steps = static_cast<int>(std::lround(spec.duration_s * spec.odometry_rate_hz));
  const int sighting_every = std::max(1, static_cast<int>(std::lround(spec.odometry_rate_hz / spec.sighting_rate_hz)));
  const Rigid2d base_from_sensor = spec.sensor.BaseFromSensor();
  for (int step = 0; step <= steps; ++step) {
    const double t = step * dt;
    d.truth.push_back({t, poses[self]});
    if (step % sighting_every == 0 && step > 0) {
      if (t >= next_blackout && blackout_end < t) {
        blackout_end = t + blackouts.Uniform(20.0, 45.0);
        next_blackout = blackout_end - spec.blackout_every_s * std::log(1.0 - blackouts.Uniform());
      }
      if (t < blackout_end) {
        d.blackout_s += sighting_every * dt;
      } else {
        const Rigid2d sensor = poses[self] * base_from_sensor;
        const auto sight = [&](int id, const Eigen::Vector2d& at, bool landmark) {
          const Eigen::Vector2d local = sensor.inverse() * at;
          const double r = local.norm(), b = std::atan2(local.y(), local.x());
          if (r < spec.sensor.min_range_m || r > spec.sensor.max_range_m || std::abs(b) > spec.sensor.field_of_view_rad / 2) return;
          if (!camera.Bernoulli(spec.detection_probability)) return;
          d.sightings.push_back({t, id, r + camera.Normal(0.0, spec.sensor.range_sigma_m),
                                 WrapAngle(b + camera.Normal(0.0, spec.sensor.bearing_sigma_rad))});
          d.other_robot_sightings += !landmark;
        };
        for (const auto& l : d.landmarks) sight(l.id, {l.x_m, l.y_m}, true);
        for (size_t k = 0; k < poses.size(); ++k)
          if (k != self) sight(static_cast<int>(k) + 1, poses[k].translation(), false);
      }
    }
    if (step == steps) break;
    for (size_t k = 0; k < poses.size(); ++k) {
      const auto [v, w] = drivers[k].Command(poses[k], dt);
      if (k == self) d.odometry.push_back({t, v, w});
      // The truth: the report scaled, lagging behind it, with the motion model's noise on top.
      const double follow = spec.response_time_s > 0 ? 1.0 - std::exp(-dt / spec.response_time_s) : 1.0;
      velocity[k] += follow * (Eigen::Vector2d(v * v_scale[k], w * w_scale[k]) - velocity[k]);
      const double v_true = velocity[k](0), w_true = velocity[k](1);
      const Eigen::Vector2d var = noise.ControlVariance(v_true, w_true, dt);
      poses[k] = localization::DriveArc(poses[k], v_true + std::sqrt(var(0)) * motion.Normal(),
                                        w_true + std::sqrt(var(1)) * motion.Normal(), dt);
    }
  }
  return d;
}

void WriteArenaDataset(const ArenaDataset& d, const fs::path& dir) {
  std::string odometry, sightings, landmarks, truth;
  for (const auto& o : d.odometry) odometry += fmt::format("{:.3f} {:.5f} {:.5f}\n", o.t_s, o.v_mps, o.w_radps);
  for (const auto& s : d.sightings) sightings += fmt::format("{:.3f} {} {:.4f} {:.5f}\n", s.t_s, s.id, s.range_m, s.bearing_rad);
  for (const auto& l : d.landmarks) landmarks += fmt::format("{} {:.4f} {:.4f}\n", l.id, l.x_m, l.y_m);
  for (const auto& p : d.truth)
    truth += fmt::format("{:.3f} {:.5f} {:.5f} {:.6f}\n", p.t_s, p.pose.translation().x(), p.pose.translation().y(), p.pose.rotation());
  io::OutputDirectory out(dir);  // nothing appears unless every file is written
  out.Add("odometry.txt", odometry);
  out.Add("observations.txt", sightings);
  out.Add("landmarks.txt", landmarks);
  out.Add("groundtruth.txt", truth);
  out.Add("truth.yaml", ToYaml(JsonArchive::ToJson(d.robot), "The true sensor and odometry of this run (sws sim range-bearing)"));
  out.Commit();
}

}  // namespace sws::sim
