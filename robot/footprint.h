// The robot's footprint: the rectangle its base covers on the ground, in its base frame, from the
// base spec's length and width (a tricycle's base frame is on its rear axle, so its rectangle is
// centred half a wheelbase ahead). The one definition the route driver, the collision monitor and
// the pedestrians' view of the robot share.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "robot/robot_spec.h"
#include "stack/common/rigid_transform.h"

namespace sws::robot {

struct Footprint {
  double center_x_m = 0.0;  // the rectangle's centre on the base frame's x axis
  double half_length_m = 0.5;
  double half_width_m = 0.32;

  double front_m() const { return center_x_m + half_length_m; }  // ahead of the base origin
  double rear_m() const { return half_length_m - center_x_m; }   // behind it
  double min_x_m() const { return center_x_m - half_length_m; }
  // The radius of the circle about the centre that holds the rectangle.
  double CircumRadius() const;
  // The corners in the map frame: rear right, front right, front left, rear left.
  std::array<Eigen::Vector2d, 4> Corners(const Rigid2d& map_from_base) const;
  // Distance from p (map frame) to the rectangle; 0 inside.
  double Distance(const Rigid2d& map_from_base, const Eigen::Vector2d& p) const;
  // Whether the rectangle and an axis-aligned box (map frame) overlap: no separating axis among
  // the box's and the rectangle's.
  bool Overlaps(const Rigid2d& map_from_base, const Eigen::AlignedBox2d& box) const;
};

Footprint FootprintOf(const BaseSpec& base);

}  // namespace sws::robot
