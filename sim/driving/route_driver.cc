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
  if (world_) obstacles_ = worlds::SidewalkObstacles(*world_);
  length_ = path_.Length();
  total_ = path_.closed ? length_ * path_.laps : length_;
}

double RouteDriver::Curvature(double s) const {
  const Eigen::Vector2d t0 = path_.TangentAt(s), t1 = path_.TangentAt(s + 3.0);
  return std::abs(std::atan2(t0.x() * t1.y() - t0.y() * t1.x(), t0.dot(t1))) / 3.0;
}

double RouteDriver::ClearOffset(const Eigen::Vector2d& xy, double t_s, double wanted, bool* wait) const {
  *wait = false;
  if (!world_) return wanted;
  // What lies within 6 m ahead: its arc position and signed sideways offset from the path.
  struct Ahead {
    double lateral, radius;
    bool pedestrian;
  };
  std::vector<Ahead> ahead;
  auto consider = [&](const Eigen::Vector2d& c, double r, bool pedestrian) {
    if ((c - xy).norm() > 7.0) return;
    double best = 1e9, best_s = s_;
    for (double ds = -0.5; ds <= 6.0; ds += 0.1) {
      const double d = (path_.PointAt(s_ + ds) - c).norm();
      if (d < best) best = d, best_s = s_ + ds;
    }
    if (best_s <= s_ - 0.5 + 1e-9 || best_s >= s_ + 6.0 - 1e-9) return;  // behind, or beyond the window
    const Eigen::Vector2d t = path_.TangentAt(best_s);
    const Eigen::Vector2d rel = c - path_.PointAt(best_s);
    ahead.push_back({t.x() * rel.y() - t.y() * rel.x(), r, pedestrian});
  };
  for (const worlds::FootprintCircle& o : obstacles_) consider(o.center, o.radius_m, false);
  for (const worlds::Pedestrian& p : world_->pedestrians) consider(p.PositionAt(t_s), p.radius_m, true);
  auto blocked_by = [&](double d, bool pedestrians_only) {
    for (const Ahead& a : ahead) {
      if (pedestrians_only && !a.pedestrian) continue;
      if (std::abs(a.lateral - d) < half_width_ + a.radius + config_.clearance_m) return true;
    }
    return false;
  };
  double best = wanted, best_cost = 1e9;
  for (double d = -config_.max_dodge_m; d <= config_.max_dodge_m + 1e-9; d += 0.05) {
    if (!blocked_by(d, false) && std::abs(d - wanted) < best_cost) best = d, best_cost = std::abs(d - wanted);
  }
  if (best_cost < 1e9) return best;
  // Every offset is blocked: wait if a person is in the way, else keep the path (a squeeze).
  if (blocked_by(wanted, true)) *wait = true;
  return wanted;
}

msgs::VelocityCommand RouteDriver::Command(const Rigid3d& map_from_base, Time t, double dt) {
  msgs::VelocityCommand cmd;
  cmd.stamp = t;
  const Eigen::Vector2d xy = map_from_base.translation().head<2>();
  // Progress: the nearest path point within a window ahead of the last one (never backwards).
  double best_s = s_, best_d = (path_.PointAt(s_) - xy).norm();
  for (double ds = 0.05; ds <= 3.0; ds += 0.05) {
    const double d = (path_.PointAt(s_ + ds) - xy).norm();
    if (d < best_d) best_d = d, best_s = s_ + ds;
  }
  if (!path_.closed) best_s = std::min(best_s, length_);
  s_ = best_s;
  cross_track_ = best_d;
  if (s_ >= total_ - (path_.closed ? 0.05 : 0.3)) {
    done_ = true;
    return cmd;  // stop
  }
  speed_offset_ = OrnsteinUhlenbeck(speed_offset_, config_.speed_sigma_mps, config_.speed_correlation_s, dt, random_);
  lateral_ = OrnsteinUhlenbeck(lateral_, config_.lateral_sigma_m, config_.lateral_correlation_s, dt, random_);

  // Steer around what is ahead, moving sideways at most 0.5 m/s.
  bool wait = false;
  const double offset = ClearOffset(xy, t.seconds(), lateral_ + dodge_, &wait);
  dodge_ += std::clamp(offset - (lateral_ + dodge_), -0.5 * dt, 0.5 * dt);
  // Look-ahead point, shifted sideways by the wander and the dodge.
  const double s_look = s_ + config_.lookahead_m;
  const Eigen::Vector2d tangent = path_.TangentAt(s_look);
  const Eigen::Vector2d target = path_.PointAt(s_look) + Eigen::Vector2d(-tangent.y(), tangent.x()) * (lateral_ + dodge_);
  const double yaw = map_from_base.Yaw();
  const Eigen::Vector2d d = target - xy;
  const double local_y = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
  const double dist2 = std::max(d.squaredNorm(), 0.25);
  const double curvature = 2.0 * local_y / dist2;  // pure pursuit

  // Slow for corners ahead (a 90 degree turn over 3 m is about 0.5 rad/m) and at the end.
  const double bend = std::max(Curvature(s_), Curvature(s_ + 1.5));
  const double corner = std::clamp(bend / 0.5, 0.0, 1.0);
  double v = config_.cruise_speed_mps + speed_offset_;
  v = v * (1 - corner) + config_.corner_speed_mps * corner;
  v = std::min(v, 0.3 + 0.6 * (total_ - s_));  // ease into the end of an open route
  cmd.linear_mps = wait ? 0.0 : std::max(0.1, v);
  cmd.angular_radps = (wait ? 0.1 : cmd.linear_mps) * curvature;
  return cmd;
}

}  // namespace sws::sim
