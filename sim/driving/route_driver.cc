#include "sim/driving/route_driver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/error.h"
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

}  // namespace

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
    : path_(std::move(path)), config_(config), random_(std::move(random)), world_(world), half_width_(half_width_m) {
  SWS_CHECK(path_.points.size() >= 2, "a drive path needs two points");
  if (world_) {
    obstacles_ = worlds::SidewalkObstacles(*world_);
    // Room on either side of the path: to the curb and to the property line (or a park path's edges).
    const worlds::WorldSpec& spec = world_->spec;
    room_ = spec.loop.polygon_m.empty()
                ? std::min(spec.loop.offset_from_curb_m, spec.grid.sidewalk_width_m - spec.loop.offset_from_curb_m)
                : spec.loop.path_width_m / 2;
  }
  length_ = path_.Length();
  total_ = path_.closed ? length_ * path_.laps : length_;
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

double RouteDriver::ClearOffset(const Eigen::Vector2d& xy, double t_s, double wanted, double current, bool* wait) const {
  *wait = false;
  // Recovering, the driver goes further out (as far as the sidewalk allows) and passes closer.
  const double wide = std::min(config_.wide_dodge_m, room_ - half_width_ - 0.1);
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
  for (const worlds::Pedestrian& p : world_->pedestrians) consider(p.PositionAt(t_s), p.radius_m, true, p.walking);
  // Free space between the robot's side at offset d and what it passes.
  auto gap = [&](double d, const Ahead& a) { return std::abs(a.lateral - d) - half_width_ - a.radius; };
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
    if (a.pedestrian && gap(best, a) < clearance && (a.walking || level_ < kMaxLevel)) *wait = true;
  }
  return best;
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
    waiting_ = false;
    return cmd;  // stop
  }
  speed_offset_ = OrnsteinUhlenbeck(speed_offset_, config_.speed_sigma_mps, config_.speed_correlation_s, dt, random_);
  lateral_ = OrnsteinUhlenbeck(lateral_, config_.lateral_sigma_m, config_.lateral_correlation_s, dt, random_);

  // Watch progress: stalled for stuck_after_s, back up (unless waiting for a person, where backing
  // up gains nothing) and try again with a wider berth; well past the place, drive normally again.
  if (s_ > mark_s_ + 0.5) mark_s_ = s_, mark_t_ = now;
  if (level_ > 0 && s_ > level_s_ + 10.0) level_ = 0;
  if (now - mark_t_ > config_.stuck_after_s && now >= back_up_until_) {
    ++recoveries_;
    level_ = std::min(level_ + 1, kMaxLevel);
    level_s_ = s_;
    mark_t_ = now;
    if (!waiting_) back_up_until_ = now + config_.back_up_s;
  }
  const bool backing_up = now < back_up_until_;

  // Steer around what is ahead: move out at most 0.5 m/s sideways, and back (or out to a recovery's
  // wide berth, where a long robot's swinging nose would brush the fences) at 0.25 m/s.
  bool wait = false;
  const double held = lateral_ + dodge_;
  const double offset = ClearOffset(xy, now, lateral_, held, &wait);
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
  waiting_ = wait && !backing_up;
  if (backing_up) {
    // Reverse, turning the heading towards the look-ahead point.
    cmd.linear_mps = -config_.back_up_speed_mps;
    cmd.angular_radps = config_.back_up_speed_mps * std::clamp(curvature, -0.6, 0.6);
  } else {
    cmd.linear_mps = wait ? 0.0 : std::max(0.1, v);
    cmd.angular_radps = (wait ? 0.1 : cmd.linear_mps) * curvature;
  }
  return cmd;
}

}  // namespace sws::sim
