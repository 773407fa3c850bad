#include "sim/driving/route_driver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/common/segment_distance.h"
#include "worlds/route_network.h"

namespace sws::sim {
namespace {

// One step of a stationary Ornstein-Uhlenbeck process with standard deviation sigma.
double OrnsteinUhlenbeck(double x, double sigma, double tau, double dt, RandomStream& r) {
  const double a = std::exp(-dt / tau);
  return a * x + sigma * std::sqrt(1 - a * a) * r.Normal();
}

int FindDestination(const worlds::World& world, const std::string& key) {
  for (const worlds::Destination& d : world.route.destinations) {
    if (std::to_string(d.number) == key || d.name == key) return d.node;
  }
  std::string known;
  for (const worlds::Destination& d : world.route.destinations) known += fmt::format("{}{} ({})", known.empty() ? "" : ", ", d.number, d.name);
  throw InputError(fmt::format("unknown destination '{}' in world '{}'; destinations: {}", key, world.spec.name, known));
}

// Distance from p to the nearest of the path's sample points.
double OffPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p) {
  double d = 1e9;
  for (const Eigen::Vector2d& q : path) d = std::min(d, (q - p).norm());
  return d;
}

constexpr double kThinPostRadius = 0.06;  // m, as the collision monitor has them
constexpr double kCrawlSpeed = 0.25;      // m/s, picking a way through where nothing faster passes
constexpr double kMaxCorrection = 0.6;    // 1/m, the footprint check's largest change of curvature

double FootprintDistance(const Rigid2d& map_from_base, const DrivenRobot& r, const Eigen::Vector2d& p) {
  return r.footprint.Distance(map_from_base, p);
}

// Distance between the footprint and the segment ab (0 when it crosses the footprint).
double FootprintDistance(const Rigid2d& map_from_base, const DrivenRobot& r, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) {
  const Rigid2d base_from_map = map_from_base.inverse();
  const Eigen::Vector2d la = base_from_map * a, lb = base_from_map * b;
  // Clip the segment to the rectangle (Liang-Barsky): anything left means they cross.
  const Eigen::Vector2d d = lb - la;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const robot::Footprint& f = r.footprint;
  const double q[4] = {la.x() + f.rear_m(), f.front_m() - la.x(), la.y() + f.half_width_m, f.half_width_m - la.y()};
  bool crosses = true;
  for (int i = 0; i < 4 && crosses; ++i) {
    if (std::abs(p[i]) < 1e-12) {
      crosses = q[i] >= 0;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      crosses = t0 <= t1;
    }
  }
  if (crosses) return 0.0;
  double dist = std::min(FootprintDistance(map_from_base, r, a), FootprintDistance(map_from_base, r, b));
  for (const auto& c : f.Corners(Rigid2d())) dist = std::min(dist, SegmentDistance(c, la, lb));
  return dist;
}

// Distance between the footprint and an axis-aligned box (0 when they overlap): two convex polygons,
// apart when an axis separates them, and then nearest at a corner of one of them.
double FootprintDistance(const Rigid2d& map_from_base, const DrivenRobot& r, const worlds::AlignedBox2d& box) {
  if (r.footprint.Overlaps(map_from_base, box)) return 0.0;
  const Eigen::Vector2d box_corners[4] = {box.min(), {box.max().x(), box.min().y()}, box.max(), {box.min().x(), box.max().y()}};
  double d = 1e18;
  for (const auto& p : r.footprint.Corners(map_from_base)) d = std::min(d, box.exteriorDistance(p));
  for (const auto& p : box_corners) d = std::min(d, FootprintDistance(map_from_base, r, p));
  return d;
}

}  // namespace

DrivenRobot DrivenRobotOf(const robot::BaseSpec& base) {
  const bool tricycle = base.kinematics == "tricycle";
  return {robot::FootprintOf(base), tricycle ? base.wheelbase_m / std::tan(base.max_steer_rad) : 0.0, base.response_time_s};
}

double DrivePath::Length() const {
  double len = 0;
  const size_t n = points.size();
  for (size_t k = 0; k + 1 < n; ++k) len += (points[k + 1] - points[k]).norm();
  if (closed && n > 1) len += (points.front() - points.back()).norm();
  return len;
}

Eigen::Vector2d DrivePath::PointAt(double s) const {
  const double len = Length();
  s = closed ? std::fmod(std::fmod(s, len) + len, len) : std::clamp(s, 0.0, len);
  const size_t n = points.size(), segments = closed ? n : n - 1;
  for (size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d a = points[k], b = points[(k + 1) % n];
    const double seg = (b - a).norm();
    if (s <= seg || k + 1 == segments) return a + (b - a) * (seg > 0 ? std::min(1.0, s / seg) : 0.0);
    s -= seg;
  }
  return points.back();
}

Eigen::Vector2d DrivePath::TangentAt(double s) const {
  const Eigen::Vector2d d = PointAt(s + 0.05) - PointAt(s - 0.05);
  return d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d::UnitX();
}

Rigid2d DrivePath::StartPose() const {
  const Eigen::Vector2d t = (points[1] - points[0]).normalized();
  return Rigid2d(points[0], std::atan2(t.y(), t.x()));
}

DrivePath LoopPath(const worlds::World& world, int laps, bool reverse) {
  DrivePath p;
  p.points = world.loop;
  if (reverse) std::reverse(p.points.begin() + 1, p.points.end());  // same start, other way round
  p.closed = true;
  p.laps = laps;
  return p;
}

DrivePath DestinationPath(const worlds::World& world, const std::string& from, const std::string& to) {
  const int a = FindDestination(world, from), b = FindDestination(world, to);
  if (a == b) throw InputError(fmt::format("route {}:{} starts where it ends", from, to));
  const auto nodes = worlds::ShortestPath(world.route, a, b);
  if (!nodes) throw InputError(fmt::format("no open route from destination {} to {} in world '{}'", from, to, world.spec.name));
  DrivePath p;
  for (int n : *nodes) p.points.push_back(world.route.nodes[n].position);
  return p;
}

RouteDriver::RouteDriver(DrivePath path, const RouteDriverConfig& config, RandomStream random, const worlds::World* world,
                         double half_width_m)
    : RouteDriver(std::move(path), config, std::move(random), world,
                  DrivenRobot{robot::Footprint{0.0, half_width_m, half_width_m}, 0.0, 0.0}) {}

RouteDriver::RouteDriver(DrivePath path, const RouteDriverConfig& config, RandomStream random, const worlds::World* world,
                         const DrivenRobot& robot, const worlds::PedestrianCrowd* pedestrians)
    : path_(std::move(path)),
      config_(config),
      random_(std::move(random)),
      world_(world),
      pedestrians_(pedestrians),
      robot_(robot) {
  SWS_CHECK(path_.points.size() >= 2, "a drive path needs two points");
  SWS_CHECK(robot.footprint.half_length_m > 0 && robot.footprint.half_width_m > 0, "a driven robot needs a footprint");
  if (world_) {
    obstacles_ = worlds::SidewalkObstacles(*world_);
    // Thin posts at the property line (fence posts, window and door supports), with the radius the
    // collision monitor gives them.
    for (const worlds::Distractor& d : world_->distractors) {
      if (d.type == worlds::DistractorType::kFencePost || d.type == worlds::DistractorType::kWindowSupport ||
          d.type == worlds::DistractorType::kDoorSupport) {
        obstacles_.push_back({d.position, kThinPostRadius, worlds::DistractorTypeName(d.type)});
      }
    }
    // Fences and shop windows: walls between the posts (the lidar hardly sees them; a person does).
    for (const worlds::SceneGeom& g : world_->geoms) {
      if (g.shape != worlds::GeomShape::kBox || (g.material != "fence_mesh" && g.material != "glass")) continue;
      const Eigen::Vector2d axis = (g.orientation * Eigen::Vector3d::UnitX()).head<2>().normalized() * g.size.x();
      const Eigen::Vector2d c = g.position.head<2>();
      walls_.push_back({c - axis, c + axis});
    }
    // Room on either side of the path: to the curb and to the property line (or a park path's edges).
    const worlds::WorldSpec& spec = world_->spec;
    room_ = spec.loop.polygon_m.empty()
                ? std::min(spec.loop.offset_from_curb_m, spec.grid.sidewalk_width_m - spec.loop.offset_from_curb_m)
                : spec.loop.path_width_m / 2;
  }
  length_ = path_.Length();
  total_ = path_.closed ? length_ * path_.laps + path_.overlap_m : length_;
}

double RouteDriver::Curvature(double s) const {
  const Eigen::Vector2d t0 = path_.TangentAt(s), t1 = path_.TangentAt(s + 3.0);
  return std::abs(std::atan2(t0.x() * t1.y() - t0.y() * t1.x(), t0.dot(t1))) / 3.0;
}

Eigen::Vector2d RouteDriver::SmoothNormal(double s) const {
  const Eigen::Vector2d d = path_.PointAt(s + 1.0) - path_.PointAt(s - 1.0);
  const Eigen::Vector2d t = d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : path_.TangentAt(s);
  return {-t.y(), t.x()};
}

double RouteDriver::ClearOffset(const Eigen::Vector2d& xy, double t_s, double wanted, double current, bool* wait,
                                bool* walker) const {
  *wait = *walker = false;
  // Recovering, the driver goes further out (as far as the sidewalk allows) and passes closer.
  const double wide = std::min(config_.wide_dodge_m, room_ - robot_.footprint.half_width_m - 0.1);
  const double reach = level_ >= 1 ? std::max(config_.max_dodge_m, wide) : config_.max_dodge_m;
  const double clearance = level_ >= 2 ? config_.clearance_m / 3 : config_.clearance_m;
  wanted = std::clamp(wanted, -reach, reach);
  current = std::clamp(current, -reach, reach);
  if (!world_) return wanted;
  // What lies within 6 m ahead: its signed sideways offset from the path.
  struct Ahead {
    double lateral, radius;
    bool pedestrian, walking;
  };
  std::vector<Ahead> ahead;
  auto consider = [&](const Eigen::Vector2d& c, double r, bool pedestrian, bool walking) {
    if ((c - xy).norm() > 7.0) return;
    double best = 1e9, best_s = s_;
    for (double ds = -0.5; ds <= 6.0; ds += 0.1) {
      const double d = (path_.PointAt(s_ + ds) - c).norm();
      if (d < best) best = d, best_s = s_ + ds;
    }
    if (best_s <= s_ - 0.5 + 1e-9 || best_s >= s_ + 6.0 - 1e-9) return;  // behind, or beyond the window
    const Eigen::Vector2d t = path_.TangentAt(best_s);
    const Eigen::Vector2d rel = c - path_.PointAt(best_s);
    ahead.push_back({t.x() * rel.y() - t.y() * rel.x(), r, pedestrian, walking});
  };
  for (const worlds::FootprintCircle& o : obstacles_) consider(o.center, o.radius_m, false, false);
  for (size_t k = 0; k < world_->pedestrians.size(); ++k) {
    const worlds::Pedestrian& p = world_->pedestrians[k];
    consider(PedestrianAt(k, t_s), p.radius_m, true, p.walking);
  }
  // Free space between the robot's side at offset d and what it passes.
  auto gap = [&](double d, const Ahead& a) { return std::abs(a.lateral - d) - robot_.footprint.half_width_m - a.radius; };
  auto blocked = [&](double d) {
    for (const Ahead& a : ahead) {
      if (gap(d, a) < clearance) return true;
    }
    return false;
  };
  double best = wanted, best_cost = 1e9;
  for (double d = -reach; d <= reach + 1e-9; d += 0.05) {
    const double cost = std::abs(d - wanted) + 0.5 * std::abs(d - current);
    if (cost < best_cost && !blocked(d)) best = d, best_cost = cost;
  }
  if (best_cost < 1e9) return best;
  // Every offset is blocked: take the one with the most room, and wait there if a person is in the
  // way (at the last recovery level, only for one who is walking and so will clear).
  double room = -1e9;
  for (double d = -reach; d <= reach + 1e-9; d += 0.05) {
    double r = 1e9;
    for (const Ahead& a : ahead) r = std::min(r, gap(d, a));
    if (r > room + 1e-9 || (std::abs(r - room) <= 1e-9 && std::abs(d - wanted) < std::abs(best - wanted))) room = r, best = d;
  }
  for (const Ahead& a : ahead) {
    if (a.pedestrian && gap(best, a) < clearance && (a.walking || level_ < kMaxLevel)) *wait = true, *walker |= a.walking;
  }
  return best;
}

Eigen::Vector2d RouteDriver::PedestrianAt(size_t k, double t_s) const {
  return pedestrians_ ? pedestrians_->Position(k) : world_->pedestrians[k].PositionAt(t_s);
}

RouteDriver::Nearby RouteDriver::SceneryNear(const Eigen::Vector2d& xy, double t_s, double radius_m) const {
  Nearby near;
  for (const worlds::FootprintCircle& o : obstacles_) {
    if ((o.center - xy).norm() < radius_m + o.radius_m) near.circles.push_back(o);
  }
  for (size_t k = 0; k < world_->pedestrians.size(); ++k) {
    const worlds::Pedestrian& p = world_->pedestrians[k];
    const Eigen::Vector2d c = PedestrianAt(k, t_s);
    if (!p.walking && (c - xy).norm() < radius_m + p.radius_m) near.circles.push_back({c, p.radius_m, "pedestrian"});
  }
  for (const worlds::Building& b : world_->buildings) {
    if (b.footprint.exteriorDistance(xy) < radius_m) near.boxes.push_back(b.footprint);
  }
  for (const Wall& w : walls_) {
    if (SegmentDistance(xy, w.a, w.b) < radius_m) near.walls.push_back(w);
  }
  // An open path's corridor goes on straight past its ends: a robot arriving at a destination
  // may overrun it by its nose.
  for (double ds = -radius_m; ds <= radius_m + 1e-9; ds += 0.1) {
    const double at = s_ + ds;
    const double clamped = path_.closed ? at : std::clamp(at, 0.0, length_);
    near.path.push_back(path_.PointAt(clamped) + path_.TangentAt(clamped) * (at - clamped));
  }
  return near;
}

double RouteDriver::Clearance(const Rigid2d& map_from_base, const Nearby& near) const {
  double clear = 1e9;
  for (const worlds::FootprintCircle& c : near.circles) {
    clear = std::min(clear, std::max(0.0, FootprintDistance(map_from_base, robot_, c.center) - c.radius_m));
  }
  for (const worlds::AlignedBox2d& b : near.boxes) clear = std::min(clear, FootprintDistance(map_from_base, robot_, b));
  for (const Wall& w : near.walls) clear = std::min(clear, FootprintDistance(map_from_base, robot_, w.a, w.b));
  if (!near.path.empty()) {
    for (const Eigen::Vector2d& corner : robot_.footprint.Corners(map_from_base)) clear = std::min(clear, room_ - OffPath(near.path, corner));
  }
  return clear;
}

double RouteDriver::ArcClearance(const Rigid2d& map_from_base, double k_now, double k, double lag_m, double length_m,
                                 const Nearby& near, Eigen::Vector2d* end) const {
  Eigen::Vector2d p = map_from_base.translation();
  double yaw = map_from_base.rotation();
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(length_m) / 0.1)));
  const double ds = length_m / n;
  double worst = 1e9;
  for (int i = 0; i < n; ++i) {
    const double s_mid = std::abs(ds) * (i + 0.5);
    const double kk = k + (k_now - k) * (lag_m > 1e-6 ? std::exp(-s_mid / lag_m) : 0.0);
    const double yaw_mid = yaw + kk * ds / 2;
    p += ds * Eigen::Vector2d(std::cos(yaw_mid), std::sin(yaw_mid));
    yaw += kk * ds;
    worst = std::min(worst, Clearance(Rigid2d(p, yaw), near));
  }
  if (end) *end = p;
  return worst;
}

std::optional<RouteDriver::Arc> RouteDriver::CheckedArc(const Rigid2d& map_from_base, double k, double speed_mps,
                                                        double t_s) {
  if (!world_) return Arc{k, speed_mps};
  // Curvatures tried: up to the tightest turn (2 1/m for a robot that turns on the spot).
  const double k_max = robot_.min_turn_radius_m > 0 ? 1 / robot_.min_turn_radius_m : 2.0;
  // The path swept at a speed: check_ahead_s long (at least 0.3 m), turning from the curvature
  // driven now to the new one over the distance covered in the robot's response time (from a
  // standstill at once: speed and turn rate rise together).
  const double lag = speed_now_ * robot_.response_time_s;
  // It cannot slow down at once: the length is at least what the speed it drives now covers.
  auto length = [&](double speed) {
    return std::copysign(std::max(0.3, std::max(std::abs(speed), speed_now_) * config_.check_ahead_s), speed);
  };
  const double reach = std::max({robot_.footprint.front_m(), robot_.footprint.rear_m(), robot_.footprint.half_width_m}) * 1.5 + 0.5;
  const Nearby near = SceneryNear(map_from_base.translation(), t_s, std::abs(length(speed_mps)) + reach);
  // No closer than the margin to anything, nor (already closer) any closer than now.
  const double need = std::min(config_.check_margin_m, Clearance(map_from_base, near)) - 1e-3;
  auto clearance = [&](double kk, double speed) {
    kk = std::clamp(kk, -k_max, k_max);
    return ArcClearance(map_from_base, speed_now_ > 0.1 ? k_now_ : kk, kk, lag, length(speed), near);
  };
  if (clearance(k, speed_mps) >= need) return Arc{k, speed_mps};
  checked_ = true;
  if (speed_mps < 0) return std::nullopt;  // backing up: stop
  // Slower (and so committed to a shorter path) on the same line; failing that, at the speed asked
  // for (then driven at corner speed) or slower, the nearest curvature that passes, the clearer side
  // first, within kMaxCorrection and ending on the sidewalk (or, off it, nearer the path than now):
  // a correction must not lead away from the path.
  const double speeds[3] = {speed_mps, std::min(speed_mps, config_.corner_speed_mps), std::min(speed_mps, kCrawlSpeed)};
  for (int i = 1; i < 3; ++i) {
    if (speeds[i] < speeds[i - 1] && clearance(k, speeds[i]) >= need) return Arc{k, speeds[i]};
  }
  std::vector<Eigen::Vector2d> local;  // the path near the robot, every 0.1 m
  for (double ds = -2.0; ds <= 6.0 + 1e-9; ds += 0.1) local.push_back(path_.PointAt(s_ + ds));
  auto off_path = [&](const Eigen::Vector2d& p) { return OffPath(local, p); };
  const double allowed = std::max(room_ - robot_.footprint.half_width_m, off_path(map_from_base.translation()));
  for (int i = 0; i < 3; ++i) {
    if (i > 0 && speeds[i] >= speeds[i - 1]) continue;
    const double drive = i == 0 ? std::min(speed_mps, config_.corner_speed_mps) : speeds[i];
    for (int j = 1; j * 0.05 <= kMaxCorrection + 1e-9; ++j) {
      std::optional<double> best;
      double best_clearance = need;
      for (double sign : {1.0, -1.0}) {
        const double kk = std::clamp(k + sign * 0.05 * j, -k_max, k_max);
        Eigen::Vector2d end;
        const double c = ArcClearance(map_from_base, speed_now_ > 0.1 ? k_now_ : kk, kk, lag, length(speeds[i]), near, &end);
        if (c >= best_clearance && off_path(end) <= allowed) best = kk, best_clearance = c;
      }
      if (best) return Arc{*best, drive};
    }
  }
  return std::nullopt;
}

msgs::VelocityCommand RouteDriver::Command(const Rigid3d& map_from_base, Time t, double dt) {
  msgs::VelocityCommand cmd;
  cmd.stamp = t;
  const double now = t.seconds();
  const Eigen::Vector2d xy = map_from_base.translation().head<2>();
  // Progress: the nearest path point within a window ahead of the last one (never backwards); the
  // window grows when the robot is far from the path, so progress is found again after a detour.
  const double window = 3.0 + std::clamp(cross_track_ - 1.0, 0.0, 7.0);
  double best_s = s_, best_d = (path_.PointAt(s_) - xy).norm();
  for (double ds = 0.05; ds <= window + 1e-9; ds += 0.05) {
    const double d = (path_.PointAt(s_ + ds) - xy).norm();
    if (d < best_d) best_d = d, best_s = s_ + ds;
  }
  if (!path_.closed) best_s = std::min(best_s, length_);
  s_ = best_s;
  cross_track_ = best_d;
  if (s_ >= total_ - (path_.closed ? 0.05 : 0.3)) {
    done_ = true;
    waiting_ = waiting_for_walker_ = false;
    return cmd;  // stop
  }
  speed_offset_ = OrnsteinUhlenbeck(speed_offset_, config_.speed_sigma_mps, config_.speed_correlation_s, dt, random_);
  lateral_ = OrnsteinUhlenbeck(lateral_, config_.lateral_sigma_m, config_.lateral_correlation_s, dt, random_);

  // Watch progress: stalled for stuck_after_s, back up (unless waiting for a person walking, who
  // will clear; from one standing, backing up gains the room to swing out wider) and try again with
  // a wider berth; well past the place, drive normally again.
  if (s_ > mark_s_ + 0.5) mark_s_ = s_, mark_t_ = now;
  if (level_ > 0 && s_ > level_s_ + 10.0) level_ = 0;
  if (now - mark_t_ > config_.stuck_after_s && now >= back_up_until_) {
    ++recoveries_;
    level_ = std::min(level_ + 1, kMaxLevel);
    level_s_ = s_;
    mark_t_ = now;
    if (!waiting_for_walker_) back_up_until_ = now + config_.back_up_s;
  }
  const bool backing_up = now < back_up_until_;

  // Steer around what is ahead: move out at most 0.5 m/s sideways, and back (or out to a recovery's
  // wide berth, where a long robot's swinging nose would brush the fences) at 0.25 m/s.
  bool wait = false, walker = false;
  const double held = lateral_ + dodge_;
  const double offset = ClearOffset(xy, now, lateral_, held, &wait, &walker);
  const double rate = std::abs(offset - lateral_) < std::abs(dodge_) || level_ > 0 ? 0.25 : 0.5;
  dodge_ += std::clamp(offset - held, -rate * dt, rate * dt);
  // Look-ahead point on the path shifted sideways by the wander and the dodge (the shift follows a
  // smoothed normal, rounding the corners of the shifted path), at least lookahead_m away: a point
  // closer than that would ask for a turn tighter than any robot makes.
  const double shift = lateral_ + dodge_;
  auto shifted = [&](double s) -> Eigen::Vector2d { return path_.PointAt(s) + SmoothNormal(s) * shift; };
  double s_look = s_ + config_.lookahead_m;
  for (double ds = 0.5 * config_.lookahead_m; ds <= config_.lookahead_m + 3.0; ds += 0.1) {
    if ((shifted(s_ + ds) - xy).norm() >= config_.lookahead_m) {
      s_look = s_ + ds;
      break;
    }
  }
  const Eigen::Vector2d target = shifted(s_look);
  const double yaw = map_from_base.Yaw();
  const Eigen::Vector2d d = target - xy;
  const double local_y = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  const double dist2 = std::max(d.squaredNorm(), 0.25);
  const double curvature = 2.0 * local_y / dist2;  // pure pursuit

  // Slow for corners ahead (a 90 degree turn over 3 m is about 0.5 rad/m), for tight turns (past a
  // corner's apex the path ahead is straight, but the robot is still turning: the lateral
  // acceleration tipped the trike over the curb there) and at the end.
  const double bend = std::max(Curvature(s_), Curvature(s_ + 1.5));
  const double corner = std::clamp(bend / 0.5, 0.0, 1.0);
  double v = config_.cruise_speed_mps + speed_offset_;
  v = v * (1 - corner) + config_.corner_speed_mps * corner;
  v = std::min(v, std::sqrt(config_.max_lateral_accel_mps2 / std::max(std::abs(curvature), 1e-6)));
  v = std::min(v, 0.3 + 0.6 * (total_ - s_));  // ease into the end of an open route
  // Speed and curvature driven since the last call: what the robot keeps doing for a moment.
  const double moved = have_last_ ? (xy - last_xy_).dot(Eigen::Vector2d(std::cos(yaw), std::sin(yaw))) : 0.0;
  speed_now_ = std::abs(moved) / dt;
  k_now_ = speed_now_ > 0.1 ? WrapAngle(yaw - last_yaw_) / moved : 0.0;
  last_xy_ = xy, last_yaw_ = yaw, have_last_ = true;

  waiting_ = wait && !backing_up;
  waiting_for_walker_ = waiting_ && walker;
  checked_ = false;
  if (waiting_) {
    cmd.angular_radps = 0.1 * curvature;  // stand, turning towards the way on
    return cmd;
  }
  // Reversing, the path's curvature is the opposite of the turn rate's sign.
  const double turn = backing_up ? std::clamp(curvature, -0.6, 0.6) : curvature;
  const double speed = backing_up ? config_.back_up_speed_mps : std::max(0.1, v);
  const std::optional<Arc> arc = CheckedArc(Rigid2d(xy, yaw), backing_up ? -turn : turn, backing_up ? -speed : speed, now);
  if (!arc) {
    if (backing_up) back_up_until_ = now;  // stop backing up
    return cmd;                            // stop; a recovery backs up when the stop lasts
  }
  if (backing_up) {
    // Reverse, turning the heading towards the look-ahead point.
    cmd.linear_mps = -config_.back_up_speed_mps;
    cmd.angular_radps = config_.back_up_speed_mps * turn;
  } else {
    cmd.linear_mps = arc->speed_mps;
    cmd.angular_radps = arc->speed_mps * arc->curvature;
  }
  return cmd;
}

std::string RouteDriver::Describe(const Rigid3d& map_from_base, Time t) const {
  const Eigen::Vector2d xy = map_from_base.translation().head<2>();
  const Rigid2d pose(xy, map_from_base.Yaw());
  std::string out = fmt::format("at ({:.2f}, {:.2f}), {:.2f} m off the path, recovery level {} after {} recoveries{}{}", xy.x(),
                                xy.y(), cross_track_, level_, recoveries_, waiting_ ? ", waiting for a pedestrian" : "",
                                checked_ ? ", held by the footprint check" : "");
  if (!world_) return out;
  const Nearby near = SceneryNear(xy, t.seconds(), 2.0);
  std::vector<std::pair<double, std::string>> things;
  for (const worlds::FootprintCircle& c : near.circles)
    things.push_back({std::max(0.0, FootprintDistance(pose, robot_, c.center) - c.radius_m), c.name});
  for (const worlds::AlignedBox2d& b : near.boxes) things.push_back({FootprintDistance(pose, robot_, b), "a building"});
  for (const Wall& w : near.walls) things.push_back({FootprintDistance(pose, robot_, w.a, w.b), "a fence or shop window"});
  std::sort(things.begin(), things.end());
  for (size_t k = 0; k < things.size() && k < 4; ++k)
    out += fmt::format("{} {} {:.2f} m from the footprint", k == 0 ? "; nearest:" : ",", things[k].second, things[k].first);
  if (!near.path.empty()) {
    Nearby edge_only;
    edge_only.path = near.path;
    const double edge = Clearance(pose, edge_only);
    out += edge < 0 ? fmt::format("; the footprint is {:.2f} m beyond the sidewalk's edge", -edge)
                    : fmt::format("; the sidewalk's edge is {:.2f} m from the footprint", edge);
  }
  return out;
}

}  // namespace sws::sim
