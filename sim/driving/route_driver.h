// The person at the controls: follows a path (the loop, or a route between two destinations) from
// ground-truth pose, as the rider pedalling the trike (section 4) or the person driving the chair
// by hand (section 6.2) does: pure pursuit with a look-ahead, a cruise speed that wanders slowly
// around its mean, slowing for corners and for tight turns, and a small, slowly varying lateral
// offset. When it makes no progress for a while (wedged against something, or waiting for a person
// who does not move) it backs up and tries again, each time allowing itself a wider berth.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "robot/footprint.h"
#include "robot/robot_spec.h"
#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"
#include "stack/msgs/velocity_command.h"
#include "worlds/pedestrian_crowd.h"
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
  double max_lateral_accel_mps2 = 0.4; // speed limit in turns: v^2 * curvature (a trike tips easily)
  double stuck_after_s = 15.0;         // no progress for this long starts a recovery
  double back_up_s = 3.0;              // a recovery first backs up this long (unless waiting for a walker)
  double back_up_speed_mps = 0.3;
  double wide_dodge_m = 1.0;           // furthest off the path when recovering (within the sidewalk)
  double check_margin_m = 0.05;        // kept between the footprint and anything seen, on the arc about to be driven
  double check_ahead_s = 1.5;          // that arc's length in time at the speed driven (at least 0.3 m)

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
    a("max_lateral_accel_mps2", max_lateral_accel_mps2, {0.05, 5.0});
    a("stuck_after_s", stuck_after_s, {1.0, 600.0});
    a("back_up_s", back_up_s, {0.0, 30.0});
    a("back_up_speed_mps", back_up_speed_mps, {0.05, 1.0});
    a("wide_dodge_m", wide_dodge_m, {0.0, 3.0});
    a("check_margin_m", check_margin_m, {0.0, 0.5});
    a("check_ahead_s", check_ahead_s, {0.0, 10.0});
  }
};

// A path to drive: a polyline, closed (a loop driven `laps` times) or open (ends at its last point).
struct DrivePath {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
  int laps = 1;
  // A closed path: how far past its start the last lap goes on (m), so that the poles seen at the
  // start are seen again at the end and close the loop in the map.
  double overlap_m = 0.0;
  double Length() const;  // one lap
  Eigen::Vector2d PointAt(double s) const;    // s wraps on closed paths, clamps on open ones
  Eigen::Vector2d TangentAt(double s) const;
  Rigid2d StartPose() const;
};

// What the driver knows of the robot it drives: the footprint (robot/footprint.h); the tightest
// turn it makes (0: turns on the spot); how long it takes to follow a new command.
struct DrivenRobot {
  robot::Footprint footprint{0.0, 0.35, 0.35};
  double min_turn_radius_m = 0.0;
  double response_time_s = 0.0;
};
// As the collision monitor sees a robot's base (its footprint).
DrivenRobot DrivenRobotOf(const robot::BaseSpec& base);

// The loop of a world (counter-clockwise, or clockwise when reversed).
DrivePath LoopPath(const worlds::World& world, int laps, bool reverse);
// The shortest open route between two destinations (1-based numbers, or names); throws
// InputError for an unknown destination or when no route connects them.
DrivePath DestinationPath(const worlds::World& world, const std::string& from, const std::string& to);

// The driver sees what a person would: the poles, benches, bikes, posts, fences and facades along
// the sidewalk and the pedestrians where they are now, and steers around them within max_dodge_m of
// the path, or waits for a pedestrian to clear. Before each command it sweeps the robot's footprint
// along the path it is about to drive for check_ahead_s (a long robot's nose swings out in a
// swerve): where that comes closer than check_margin_m to anything but a walking pedestrian (who is
// left to the dodge and the wait), or to the sidewalk's edge (the curb, the property line: the
// path's corridor of the sidewalk's half width), it slows down, or takes the nearest curvature that does not
// (a small correction that stays on the sidewalk), and stops when there is none. Without a world it
// only follows the path. Progress is watched: after stuck_after_s without any, the driver backs up
// (when not waiting for a walker, who will clear) and raises its recovery level, which widens the
// berth it may take (wide_dodge_m), shrinks the clearance it insists on, and finally lets it squeeze
// past a person who does not move instead of waiting; the level drops back once the driver is well
// past the place.
class RouteDriver {
 public:
  // `pedestrians`, when given, is where the world's pedestrians are (the simulation's crowd, which
  // gives way to the robot); without it they are where their free walk puts them.
  RouteDriver(DrivePath path, const RouteDriverConfig& config, RandomStream random, const worlds::World* world,
              const DrivenRobot& robot, const worlds::PedestrianCrowd* pedestrians = nullptr);
  // Knowing only the robot's half width (m): the footprint is taken as a square about the base
  // origin, so a long robot's nose goes unchecked; pass DrivenRobotOf(base) where the base is known.
  RouteDriver(DrivePath path, const RouteDriverConfig& config, RandomStream random, const worlds::World* world = nullptr,
              double half_width_m = 0.35);

  // The command for the robot at `map_from_base` at time t; call once per control period dt.
  msgs::VelocityCommand Command(const Rigid3d& map_from_base, Time t, double dt_s);
  bool done() const { return done_; }
  double progress_m() const { return s_; }      // arc length driven along the path (all laps)
  double total_m() const { return total_; }
  double cross_track_m() const { return cross_track_; }  // distance from the path at the last call
  int recoveries() const { return recoveries_; }           // times progress stalled and was recovered
  int recovery_level() const { return level_; }            // 0 normal, up to kMaxLevel
  bool waiting() const { return waiting_; }                // stopped for a pedestrian at the last call
  bool checked() const { return checked_; }                // the footprint check changed the last command
  // Where the driver is and why it may not get on, for an error message: its place on the path,
  // recovery level, whether it waits, and the nearest scenery with its clearance from the footprint.
  std::string Describe(const Rigid3d& map_from_base, Time t) const;

  static constexpr int kMaxLevel = 3;

 private:
  double Curvature(double s) const;  // heading change per metre around s
  // Where pedestrian k is at t_s: the crowd's position when the driver has it, else the free walk's.
  Eigen::Vector2d PedestrianAt(size_t k, double t_s) const;
  // The sideways offset from the path that passes everything ahead with clearance, nearest
  // `wanted` and, less strongly, `current` (so a dodge holds its side); sets *wait when only a
  // pedestrian blocks every offset, and *walker when one of those is walking.
  double ClearOffset(const Eigen::Vector2d& xy, double t_s, double wanted, double current, bool* wait, bool* walker) const;
  // What the footprint check looks at near the robot: circles (static scenery, standing pedestrians),
  // building footprints, and walls (fences, shop windows) as segments.
  struct Wall {
    Eigen::Vector2d a, b;
  };
  struct Nearby {
    std::vector<worlds::FootprintCircle> circles;
    std::vector<worlds::AlignedBox2d> boxes;
    std::vector<Wall> walls;
    // The path around the robot's place on it, every 0.1 m: the sidewalk is what lies within
    // room_ of it, and its edge (a curb, a park path's border) is kept to as to the rest.
    std::vector<Eigen::Vector2d> path;
  };
  Nearby SceneryNear(const Eigen::Vector2d& xy, double t_s, double radius_m) const;
  // Smallest distance from the footprint at `map_from_base` to anything in `near` (m; 0 touching),
  // and from its corners to the sidewalk's edge (negative: that far beyond it).
  double Clearance(const Rigid2d& map_from_base, const Nearby& near) const;
  // Smallest clearance along the path driven length_m from the pose (negative: backwards) when the
  // curvature (1/m) goes from k_now to k over lag_m (first order), sampled every 0.1 m; *end, when
  // given, is where the base origin ends up.
  double ArcClearance(const Rigid2d& map_from_base, double k_now, double k, double lag_m, double length_m,
                      const Nearby& near, Eigen::Vector2d* end = nullptr) const;
  // The footprint check: curvature `k` (1/m, of the path driven) at `speed_mps` (< 0 backing up)
  // when the footprint swept along it keeps check_margin_m from everything seen; else (forwards
  // only; sets checked_) the same curvature slower, or the nearest one that passes within
  // kMaxCorrection and stays on the sidewalk, slowed; nullopt when none does.
  struct Arc {
    double curvature, speed_mps;
  };
  std::optional<Arc> CheckedArc(const Rigid2d& map_from_base, double k, double speed_mps, double t_s);
  // The path's unit normal (to the left), from a tangent smoothed over +-1 m so that offset paths
  // round the path's corners.
  Eigen::Vector2d SmoothNormal(double s) const;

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
  bool waiting_ = false;
  bool waiting_for_walker_ = false;
  bool checked_ = false;
  // The pose at the last call, and the speed (m/s) and curvature (1/m) driven since.
  Eigen::Vector2d last_xy_ = Eigen::Vector2d::Zero();
  double last_yaw_ = 0.0;
  bool have_last_ = false;
  double speed_now_ = 0.0, k_now_ = 0.0;
  // Progress watch and recovery.
  double mark_s_ = 0.0, mark_t_ = 0.0;  // the last time progress was made, and where
  double back_up_until_ = -1.0;         // backing up until this time
  int level_ = 0;
  double level_s_ = 0.0;                // where the level was last raised
  int recoveries_ = 0;
  const worlds::World* world_ = nullptr;
  const worlds::PedestrianCrowd* pedestrians_ = nullptr;
  DrivenRobot robot_;  // what the driver knows of the robot
  double room_ = 1e9;  // from the path to the sidewalk's edge on either side
  std::vector<worlds::FootprintCircle> obstacles_;  // static: poles, benches, bikes, thin posts
  std::vector<Wall> walls_;                         // fences and shop windows, as segments
};

}  // namespace sws::sim
