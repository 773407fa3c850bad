// The person at the controls: follows a path (the loop, or a route between two destinations) from
// ground-truth pose, as the rider pedalling the trike (section 4) or the person driving the chair
// by hand (section 6.2) does: pure pursuit with a look-ahead, a cruise speed that wanders slowly
// around its mean, slowing for corners, and a small, slowly varying lateral offset.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"
#include "stack/msgs/velocity_command.h"
#include "worlds/world.h"

namespace sws::sim {

struct RouteDriverConfig {
  double cruise_speed_mps = 1.0;       // the paper aimed for about 1 m/s with the trike
  double speed_sigma_mps = 0.12;       // human speed variation (stationary standard deviation)
  double speed_correlation_s = 8.0;
  double corner_speed_mps = 0.55;      // speed through a 90 degree turn
  double lateral_sigma_m = 0.12;       // wander across the sidewalk
  double lateral_correlation_s = 6.0;
  double lookahead_m = 1.6;
  double clearance_m = 0.15;           // kept between the robot's side and what it passes
  double max_dodge_m = 0.7;            // furthest the driver moves off the path to pass something

  template <class A>
  void Visit(A& a) {
    a("cruise_speed_mps", cruise_speed_mps, {0.1, 3.0});
    a("speed_sigma_mps", speed_sigma_mps, {0.0, 1.0});
    a("speed_correlation_s", speed_correlation_s, {0.1, 600.0});
    a("corner_speed_mps", corner_speed_mps, {0.1, 3.0});
    a("lateral_sigma_m", lateral_sigma_m, {0.0, 1.0});
    a("lateral_correlation_s", lateral_correlation_s, {0.1, 600.0});
    a("lookahead_m", lookahead_m, {0.3, 10.0});
    a("clearance_m", clearance_m, {0.0, 2.0});
    a("max_dodge_m", max_dodge_m, {0.0, 3.0});
  }
};

// A path to drive: a polyline, closed (a loop driven `laps` times) or open (ends at its last point).
struct DrivePath {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
  int laps = 1;
  double Length() const;  // one lap
  Eigen::Vector2d PointAt(double s) const;    // s wraps on closed paths, clamps on open ones
  Eigen::Vector2d TangentAt(double s) const;
  Rigid2d StartPose() const;
};

// The loop of a world (counter-clockwise, or clockwise when reversed).
DrivePath LoopPath(const worlds::World& world, int laps, bool reverse);
// The shortest open route between two destinations (1-based numbers, or names); throws
// InputError for an unknown destination or when no route connects them.
DrivePath DestinationPath(const worlds::World& world, const std::string& from, const std::string& to);

// The driver sees what a person would: the poles, benches and bikes on the sidewalk and the
// pedestrians where they are now, and steers around them within max_dodge_m of the path, or waits
// for a pedestrian to clear. Without a world it only follows the path.
class RouteDriver {
 public:
  RouteDriver(DrivePath path, const RouteDriverConfig& config, RandomStream random, const worlds::World* world = nullptr,
              double half_width_m = 0.35);

  // The command for the robot at `map_from_base` at time t; call once per control period dt.
  msgs::VelocityCommand Command(const Rigid3d& map_from_base, Time t, double dt_s);
  bool done() const { return done_; }
  double progress_m() const { return s_; }      // arc length driven along the path (all laps)
  double total_m() const { return total_; }
  double cross_track_m() const { return cross_track_; }  // distance from the path at the last call

 private:
  double Curvature(double s) const;  // heading change per metre around s
  // The sideways offset from the path, nearest `wanted`, that passes everything ahead with
  // clearance; sets *wait when only a pedestrian blocks every offset.
  double ClearOffset(const Eigen::Vector2d& xy, double t_s, double wanted, bool* wait) const;

  DrivePath path_;
  RouteDriverConfig config_;
  RandomStream random_;
  double length_ = 0.0;
  double total_ = 0.0;
  double s_ = 0.0;
  double speed_offset_ = 0.0;
  double lateral_ = 0.0;
  double cross_track_ = 0.0;
  double dodge_ = 0.0;  // current sideways offset added to the wander
  bool done_ = false;
  const worlds::World* world_ = nullptr;
  double half_width_ = 0.35;
  std::vector<worlds::FootprintCircle> obstacles_;
};

}  // namespace sws::sim
