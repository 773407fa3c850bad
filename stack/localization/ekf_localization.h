// A textbook EKF localization with known correspondences (Thrun, Burgard and Fox 2005, table
// 7.2), the baseline the pole particle filter is measured against on range-bearing data: the
// state is the robot's pose (x, y, theta) and its covariance; the prediction is the velocity
// motion model's arc with its control noise M = diag(a1 v^2 + a2 w^2, a3 v^2 + a4 w^2) carried
// through the arc's Jacobians; each sighting [range, bearing] of a landmark whose id the sensor
// read is one EKF update with Q = diag(range_sigma^2, bearing_sigma^2). A sighting without an id,
// or of an id the map does not have, is not used: there is no data association here.
#pragma once

#include <Eigen/Core>
#include <unordered_map>
#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/localization/landmark_grid.h"
#include "stack/localization/pole_observation.h"
#include "stack/localization/velocity_motion_model.h"

namespace sws::localization {

class EkfLocalization {
 public:
  EkfLocalization(const std::vector<MapLandmark>& map, const VelocityMotionModelConfig& motion, double range_sigma_m,
                  double bearing_sigma_rad);

  void Initialize(const Rigid2d& pose, const Eigen::Matrix3d& covariance);
  void Predict(double v_mps, double omega_radps, double dt_s);
  // One scan's sightings from a sensor at base_from_sensor, with the ids it read (one per
  // observation; -1: none). Returns how many were used.
  int Update(const std::vector<PoleMeasurement>& observations, const Rigid2d& base_from_sensor,
             const std::vector<int>& landmark_ids);

  Rigid2d pose() const { return Rigid2d(mean_.head<2>(), mean_(2)); }
  const Eigen::Matrix3d& covariance() const { return covariance_; }

 private:
  std::unordered_map<int, Eigen::Vector2d> landmarks_;  // id -> position
  VelocityMotionModel motion_;
  Eigen::Matrix2d q_;
  Eigen::Vector3d mean_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance_ = Eigen::Matrix3d::Identity();
};

}  // namespace sws::localization
