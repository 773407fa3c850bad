#include "robot/footprint.h"

#include <algorithm>
#include <cmath>

namespace sws::robot {

double Footprint::CircumRadius() const { return std::hypot(half_length_m, half_width_m); }

std::array<Eigen::Vector2d, 4> Footprint::Corners(const Rigid2d& map_from_base) const {
  const double x0 = min_x_m(), x1 = center_x_m + half_length_m;
  return {map_from_base * Eigen::Vector2d(x0, -half_width_m), map_from_base * Eigen::Vector2d(x1, -half_width_m),
          map_from_base * Eigen::Vector2d(x1, half_width_m), map_from_base * Eigen::Vector2d(x0, half_width_m)};
}

double Footprint::Distance(const Rigid2d& map_from_base, const Eigen::Vector2d& p) const {
  const Eigen::Vector2d l = map_from_base.inverse() * p;
  const double dx = std::max({-rear_m() - l.x(), l.x() - front_m(), 0.0});
  const double dy = std::max(std::abs(l.y()) - half_width_m, 0.0);
  return std::hypot(dx, dy);
}

bool Footprint::Overlaps(const Rigid2d& map_from_base, const Eigen::AlignedBox2d& box) const {
  const std::array<Eigen::Vector2d, 4> corners = Corners(map_from_base);
  const Eigen::Vector2d box_corners[4] = {box.min(), {box.max().x(), box.min().y()}, box.max(), {box.min().x(), box.max().y()}};
  const Eigen::Matrix2d rot = map_from_base.RotationMatrix();
  const Eigen::Vector2d axes[4] = {Eigen::Vector2d::UnitX(), Eigen::Vector2d::UnitY(), rot.col(0), rot.col(1)};
  for (const Eigen::Vector2d& a : axes) {
    double lo1 = 1e18, hi1 = -1e18, lo2 = 1e18, hi2 = -1e18;
    for (const auto& p : corners) lo1 = std::min(lo1, p.dot(a)), hi1 = std::max(hi1, p.dot(a));
    for (const auto& p : box_corners) lo2 = std::min(lo2, p.dot(a)), hi2 = std::max(hi2, p.dot(a));
    if (hi1 < lo2 || hi2 < lo1) return false;
  }
  return true;
}

Footprint FootprintOf(const BaseSpec& base) {
  return {base.kinematics == "tricycle" ? base.wheelbase_m / 2 : 0.0, base.length_m / 2, base.width_m / 2};
}

}  // namespace sws::robot
