#include "sim/simulation/collision_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sws::sim {

CollisionMonitor::CollisionMonitor(const worlds::World& world, const robot::BaseSpec& base) : world_(world) {
  const double cx = base.kinematics == "tricycle" ? base.wheelbase_m / 2 : 0.0;
  x_min_ = cx - base.length_m / 2;
  x_max_ = cx + base.length_m / 2;
  half_width_ = base.width_m / 2;
  for (const worlds::FootprintCircle& c : worlds::SidewalkObstacles(world)) static_circles_.push_back({c.center, c.radius_m, c.name});
  for (const worlds::Distractor& d : world.distractors) {
    const bool thin_post = d.type == worlds::DistractorType::kWindowSupport || d.type == worlds::DistractorType::kDoorSupport ||
                           d.type == worlds::DistractorType::kFencePost;
    if (thin_post) static_circles_.push_back({d.position, 0.06, worlds::DistractorTypeName(d.type)});
  }
}

bool CollisionMonitor::Touches(const Rigid2d& map_from_base, const Eigen::Vector2d& c, double r) const {
  const Eigen::Vector2d local = map_from_base.inverse() * c;
  const Eigen::Vector2d nearest(std::clamp(local.x(), x_min_, x_max_), std::clamp(local.y(), -half_width_, half_width_));
  return (local - nearest).norm() < r;
}

bool CollisionMonitor::Touches(const Rigid2d& map_from_base, const worlds::AlignedBox2d& box) const {
  // Separating axis test between the footprint (oriented) and the box (axis aligned).
  const Eigen::Matrix2d rot = map_from_base.RotationMatrix();
  const Eigen::Vector2d corners_local[4] = {{x_min_, -half_width_}, {x_max_, -half_width_}, {x_max_, half_width_}, {x_min_, half_width_}};
  Eigen::Vector2d corners[4];
  for (int i = 0; i < 4; ++i) corners[i] = map_from_base * corners_local[i];
  const Eigen::Vector2d box_corners[4] = {box.min(), {box.max().x(), box.min().y()}, box.max(), {box.min().x(), box.max().y()}};
  const Eigen::Vector2d axes[4] = {Eigen::Vector2d::UnitX(), Eigen::Vector2d::UnitY(), rot.col(0), rot.col(1)};
  for (const Eigen::Vector2d& a : axes) {
    double lo1 = 1e18, hi1 = -1e18, lo2 = 1e18, hi2 = -1e18;
    for (const auto& p : corners) lo1 = std::min(lo1, p.dot(a)), hi1 = std::max(hi1, p.dot(a));
    for (const auto& p : box_corners) lo2 = std::min(lo2, p.dot(a)), hi2 = std::max(hi2, p.dot(a));
    if (hi1 < lo2 || hi2 < lo1) return false;
  }
  return true;
}

int CollisionMonitor::Check(const Rigid3d& map_from_base, double t, const worlds::PedestrianCrowd& pedestrians) {
  const Rigid2d pose(map_from_base.translation().head<2>(), map_from_base.Yaw());
  const double reach = std::max({std::abs(x_min_), std::abs(x_max_), half_width_}) * 1.5 + 1.0;
  std::vector<std::string> now;
  for (const Circle& c : static_circles_) {
    if ((c.center - pose.translation()).norm() < reach + c.radius && Touches(pose, c.center, c.radius)) now.push_back(c.name);
  }
  for (size_t i = 0; i < world_.buildings.size(); ++i) {
    const worlds::AlignedBox2d& b = world_.buildings[i].footprint;
    if (std::sqrt(b.squaredExteriorDistance(pose.translation())) < reach && Touches(pose, b)) {
      now.push_back(fmt::format("building {}", i));
    }
  }
  for (size_t k = 0; k < world_.pedestrians.size(); ++k) {
    const worlds::Pedestrian& p = world_.pedestrians[k];
    const Eigen::Vector2d c = pedestrians.Position(k);
    if ((c - pose.translation()).norm() < reach + p.radius_m && Touches(pose, c, p.radius_m)) {
      now.push_back(fmt::format("pedestrian {}", p.id));
    }
  }
  for (const std::string& name : now) {
    if (std::find(in_contact_.begin(), in_contact_.end(), name) == in_contact_.end()) events_.push_back({t, name});
  }
  in_contact_ = std::move(now);
  return static_cast<int>(in_contact_.size());
}

}  // namespace sws::sim
