// GPS with multipath: errors follow first-order Gauss-Markov processes in time (correlated, as
// real GPS errors are), grow near building facades and under tree crowns (the paper's Fig. 2),
// and are pushed away from the nearest facade (reflections lengthen the paths). The receiver's
// reported covariance admits only part of the multipath error: optimistic where it is worst.
#pragma once

#include <optional>

#include "robot/robot_spec.h"
#include "stack/common/random.h"
#include "stack/msgs/gps_fix.h"
#include "worlds/world.h"

namespace sws::sim {

class GpsModel {
 public:
  GpsModel(const robot::GpsSpec& spec, const worlds::World& world, RandomStream random);

  // A fix when due at `now` for an antenna at map position `antenna_map`.
  std::optional<msgs::GpsFix> Sample(Time now, const Eigen::Vector3d& antenna_map);

  // The multipath standard deviation at a map point (m): facade and canopy terms.
  double MultipathSigma(const Eigen::Vector2d& xy) const;
  // The last fix's true horizontal error (m), for tests and metrics.
  const Eigen::Vector2d& last_error() const { return last_error_; }

 private:
  // Distance to the nearest building footprint and the unit direction away from it.
  std::pair<double, Eigen::Vector2d> NearestFacade(const Eigen::Vector2d& xy) const;

  robot::GpsSpec spec_;
  const worlds::World& world_;
  RandomStream random_;
  Duration period_;
  Time next_;
  Eigen::Vector2d open_error_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d multipath_unit_ = Eigen::Vector2d::Zero();  // unit-variance process
  double vertical_error_ = 0.0;
  Eigen::Vector2d last_error_ = Eigen::Vector2d::Zero();
};

}  // namespace sws::sim
