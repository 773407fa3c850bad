// A synthetic range-bearing dataset with the traits of the indoor multi-robot recordings people
// bring (docs/range-bearing.md): fifteen landmarks 1-3 m apart in an 8 x 6 m arena, a slow robot
// that drives to random goals, stops and turns in place, odometry that reports the commanded
// velocities (its turn rate 10-40 % off the true one, its speed a few percent, and the robot
// answering each command with a lag), a forward camera with a 60 degree field of view that sees
// landmarks at 1-5 m with about 0.1 m and 3 degrees of
// noise and reads their ids, blackouts of tens of seconds without a sighting, and other robots
// wandering the arena whose ids the camera reads too (they are no landmarks). It writes the
// files `sws import range-bearing` reads, and the true description of the robot (what `sws
// calibrate` should recover).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/localization/range_bearing_robot.h"

namespace sws::sim {

struct ArenaDatasetSpec {
  uint64_t seed = 1;  // the arena's landmarks and the robots' error constants (one "dataset")
  int robot = 1;      // which robot drives, 1..robots: its own drive and odometry errors
  int robots = 5;
  double duration_s = 900.0;
  double arena_x_m = 8.0, arena_y_m = 6.0;
  int landmarks = 15;
  double landmark_min_spacing_m = 1.0;
  double odometry_rate_hz = 20.0;
  double sighting_rate_hz = 5.0;
  double detection_probability = 0.8;
  double speed_mps = 0.15;      // commanded while driving
  double turn_rate_radps = 0.4;  // commanded while turning in place
  double max_stop_s = 6.0;
  double turn_rate_error_min = 0.1, turn_rate_error_max = 0.4;  // |true w / reported w - 1|
  double speed_error_max = 0.05;                                 // |true v / reported v - 1|
  double response_time_s = 0.3;  // the true velocities follow the commanded ones with this lag (first order)
  double blackout_every_s = 120.0;  // on average; each lasts 20-45 s
  localization::LandmarkSensorModel sensor{0.1, 0.0524, 1.0, 5.0, 1.047, 0.0, 0.0, 0.0};
  // The true (v, w) around the corrected report, per odometry period: the velocity motion model's
  // a1..a4 (variances per (m/s)^2 and (rad/s)^2).
  localization::VelocityMotionModelConfig odometry_noise{0.01, 0.0005, 0.0, 0.01, 0.0};
};

struct ArenaDataset {
  struct Odometry { double t_s, v_mps, w_radps; };
  struct Sighting { double t_s; int id; double range_m, bearing_rad; };
  struct Landmark { int id; double x_m, y_m; };
  struct Truth { double t_s; Rigid2d pose; };
  std::vector<Odometry> odometry;
  std::vector<Sighting> sightings;
  std::vector<Landmark> landmarks;
  std::vector<Truth> truth;
  localization::RangeBearingRobot robot;  // the true description
  int other_robot_sightings = 0;
  double blackout_s = 0.0;  // time with the camera dark
};

ArenaDataset GenerateArenaDataset(const ArenaDatasetSpec& spec);

// odometry.txt, observations.txt, landmarks.txt, groundtruth.txt (the `sws import range-bearing`
// formats) and truth.yaml (the true RangeBearingRobot) into dir, created if needed; all of them
// or none.
void WriteArenaDataset(const ArenaDataset& dataset, const std::filesystem::path& dir);

}  // namespace sws::sim
