#include "sim/simulation/collision_monitor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sws::sim {

CollisionMonitor::CollisionMonitor(const worlds::World& world, const robot::BaseSpec& base)
    : world_(world), footprint_(robot::FootprintOf(base)) {
  for (const worlds::FootprintCircle& c : worlds::SidewalkObstacles(world)) static_circles_.push_back({c.center, c.radius_m, c.name});
  for (const worlds::Distractor& d : world.distractors) {
    const bool thin_post = d.type == worlds::DistractorType::kWindowSupport || d.type == worlds::DistractorType::kDoorSupport ||
                           d.type == worlds::DistractorType::kFencePost;
    if (thin_post) static_circles_.push_back({d.position, 0.06, worlds::DistractorTypeName(d.type)});
  }
}

bool CollisionMonitor::Touches(const Rigid2d& map_from_base, const Eigen::Vector2d& c, double r) const {
  const Eigen::Vector2d local = map_from_base.inverse() * c;
  const double half_width = footprint_.half_width_m;
  const Eigen::Vector2d nearest(std::clamp(local.x(), footprint_.min_x_m(), footprint_.front_m()), std::clamp(local.y(), -half_width, half_width));
  return (local - nearest).norm() < r;
}

bool CollisionMonitor::Touches(const Rigid2d& map_from_base, const worlds::AlignedBox2d& box) const {
  return footprint_.Overlaps(map_from_base, box);
}

int CollisionMonitor::Check(const Rigid3d& map_from_base, double t, const worlds::PedestrianCrowd& pedestrians) {
  const Rigid2d pose(map_from_base.translation().head<2>(), map_from_base.Yaw());
  const double reach = std::max({std::abs(footprint_.min_x_m()), std::abs(footprint_.front_m()), footprint_.half_width_m}) * 1.5 + 1.0;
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
