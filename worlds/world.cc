#include "worlds/world.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stack/common/error.h"

namespace sws::worlds {

const char* PoleTypeName(PoleType type) {
  switch (type) {
    case PoleType::kTree: return "tree";
    case PoleType::kParkingMeter: return "parking_meter";
    case PoleType::kLampPost: return "lamp_post";
    case PoleType::kStreetSign: return "street_sign";
    case PoleType::kFireHydrant: return "fire_hydrant";
  }
  return "unknown";
}

const char* DistractorTypeName(DistractorType type) {
  switch (type) {
    case DistractorType::kFacadeCorner: return "facade_corner";
    case DistractorType::kWindowSupport: return "window_support";
    case DistractorType::kDoorSupport: return "door_support";
    case DistractorType::kFencePost: return "fence_post";
    case DistractorType::kStandingPedestrian: return "standing_pedestrian";
    case DistractorType::kWalkingPedestrian: return "walking_pedestrian";
    case DistractorType::kBench: return "bench";
    case DistractorType::kBike: return "bike";
    case DistractorType::kBaggedMeter: return "bagged_meter";
  }
  return "unknown";
}

namespace {

// Arc length s wrapped into [0, length) and the segment of the closed polyline it falls on.
std::pair<size_t, double> LocateOnClosedPolyline(const std::vector<Eigen::Vector2d>& path, double length, double s) {
  SWS_CHECK(!path.empty() && length > 0, "empty polyline");
  s = std::fmod(s, length);
  if (s < 0) s += length;
  for (size_t k = 0; k < path.size(); ++k) {
    const double seg = (path[(k + 1) % path.size()] - path[k]).norm();
    if (s <= seg || k + 1 == path.size()) return {k, std::min(s, seg)};
    s -= seg;
  }
  return {0, 0.0};
}

Eigen::Vector2d PointOnClosedPolyline(const std::vector<Eigen::Vector2d>& path, double length, double s) {
  if (path.size() == 1) return path[0];
  const auto [k, t] = LocateOnClosedPolyline(path, length, s);
  const Eigen::Vector2d a = path[k], b = path[(k + 1) % path.size()];
  return a + (b - a).normalized() * t;
}

Eigen::Vector2d TangentOnClosedPolyline(const std::vector<Eigen::Vector2d>& path, double length, double s) {
  if (path.size() == 1) return Eigen::Vector2d::UnitX();
  const auto [k, t] = LocateOnClosedPolyline(path, length, s);
  (void)t;
  return (path[(k + 1) % path.size()] - path[k]).normalized();
}

}  // namespace

Eigen::Vector2d Pedestrian::PositionAt(double t_s) const {
  return PointOnClosedPolyline(path, path_length_m, start_s_m + speed_mps * t_s);
}

double Pedestrian::HeadingAt(double t_s) const {
  const Eigen::Vector2d d = TangentOnClosedPolyline(path, path_length_m, start_s_m + speed_mps * t_s);
  return std::atan2(d.y(), d.x()) + (speed_mps < 0 ? M_PI : 0.0);
}

std::optional<int> World::BlockAt(const Eigen::Vector2d& xy) const {
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i].curb_box.contains(xy)) return static_cast<int>(i);
  }
  return std::nullopt;
}

double World::SurfaceElevation(const Eigen::Vector2d& xy) const {
  const double ground = terrain.Elevation(xy);
  const double curb = spec.grid.curb_height_m;
  if (BlockAt(xy)) return ground + curb;
  for (const Ramp& r : ramps) {
    const Eigen::Vector2d d = xy - r.curb_center;
    const double along = d.dot(r.outward);
    const double lateral = std::abs(d.x() * r.outward.y() - d.y() * r.outward.x());
    if (along >= 0 && along <= r.length_m && lateral <= r.half_width_m) return ground + curb * (1 - along / r.length_m);
  }
  return ground;
}

Eigen::Vector2d World::LoopPoint(double s_m) const { return PointOnClosedPolyline(loop, loop_length_m, s_m); }

Eigen::Vector2d World::LoopTangent(double s_m) const { return TangentOnClosedPolyline(loop, loop_length_m, s_m); }

std::vector<FootprintCircle> SidewalkObstacles(const World& world) {
  std::vector<FootprintCircle> out;
  for (const Pole& p : world.poles) out.push_back({p.position, p.radius_m, "pole " + std::to_string(p.id) + " (" + PoleTypeName(p.type) + ")"});
  for (const Distractor& d : world.distractors) {
    if (d.length_m <= 0) continue;
    // Circles of the footprint's width along its length.
    const Eigen::Vector2d axis(std::cos(d.yaw_rad), std::sin(d.yaw_rad));
    const double r = d.width_m / 2;
    const int n = std::max(1, static_cast<int>(std::ceil(d.length_m / d.width_m)));
    for (int k = 0; k < n; ++k) {
      const double along = (n == 1) ? 0.0 : -d.length_m / 2 + r + (d.length_m - 2 * r) * k / (n - 1);
      out.push_back({d.position + axis * along, r, DistractorTypeName(d.type)});
    }
  }
  return out;
}

std::pair<double, double> World::NearestOnLoop(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity(), best_s = 0.0, s = 0.0;
  for (size_t k = 0; k < loop.size(); ++k) {
    const Eigen::Vector2d a = loop[k], b = loop[(k + 1) % loop.size()];
    const double len = (b - a).norm();
    const double t = std::clamp((p - a).dot(b - a) / (len * len), 0.0, 1.0);
    const double d = (a + (b - a) * t - p).norm();
    if (d < best) best = d, best_s = s + t * len;
    s += len;
  }
  return {best_s, best};
}

double World::MaxGrade() const {
  double max_grade = 0.0;
  const auto& xk = terrain.x_knots();
  const auto& yk = terrain.y_knots();
  // The gradient is constant between knots: sample each interval's midpoint.
  auto mids = [](const std::vector<double>& k) {
    std::vector<double> m = {k.empty() ? 0.0 : k.front() - 1.0};
    for (size_t i = 0; i + 1 < k.size(); ++i) m.push_back((k[i] + k[i + 1]) / 2);
    return m;
  };
  for (double x : mids(xk)) {
    for (double y : mids(yk)) max_grade = std::max(max_grade, terrain.Gradient({x, y}).norm());
  }
  return max_grade;
}

}  // namespace sws::worlds
