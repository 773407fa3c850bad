// The pole observation of the chair's localization (paper section 5.4): z = [range, bearing,
// signature] of a landmark mu = [x, y, s] (map frame; s its radius) seen from the sensor's pose,
// the Jacobian H of the prediction with respect to the landmark, the innovation covariance
// Q_j = H Sigma_j H' + Q, and the association weight of Eq. 20,
//   w_j = |2 pi Q_j|^-1/2 exp(-1/2 (z - z_j)' Q_j^-1 (z - z_j)),
// with the bearing difference wrapped to (-pi, pi].
#pragma once

#include <Eigen/Core>

#include "stack/common/rigid_transform.h"

namespace sws::localization {

using PoleMeasurement = Eigen::Vector3d;  // range_m, bearing_rad (x forward, counter-clockwise), signature_m

struct PredictedPole {
  PoleMeasurement z = PoleMeasurement::Zero();
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();  // d z / d [x, y, s] of the landmark
};

// map_from_sensor: the sensor's planar pose; landmark: [x, y, s].
PredictedPole PredictPole(const Rigid2d& map_from_sensor, const Eigen::Vector3d& landmark);

// Where observation z puts the pole's axis in the frame of frame_from_sensor (the inverse of
// PredictPole's range and bearing).
Eigen::Vector2d SightedPoint(const Rigid2d& frame_from_sensor, const PoleMeasurement& z);

// d z / d [x, y, theta] of the base's pose map_from_base, for a sensor at base_from_sensor, by
// central differences (the filters' pose updates and their gates).
Eigen::Matrix3d PoleJacobianInPose(const Rigid2d& map_from_base, const Rigid2d& base_from_sensor, const Eigen::Vector3d& landmark);

// z - z_hat with the bearing wrapped.
PoleMeasurement Innovation(const PoleMeasurement& z, const PoleMeasurement& z_hat);

// A landmark's estimate: mean [x, y, s] and its covariance.
struct LandmarkState {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

// Where a sensor expects to see a landmark: at a range in [min_range_m, range_m] and a bearing
// within the field of view, centred on the sensor's x axis.
struct SensorView {
  double min_range_m = 0.0;
  double range_m = 8.0;
  double field_of_view_rad = 4.71;
  bool Sees(const Rigid2d& map_from_sensor, const Eigen::Vector3d& landmark) const;
};

struct PoleLikelihood {
  double weight = 0.0;         // Eq. 20
  double mahalanobis2 = 0.0;   // (z - z_j)' Q_j^-1 (z - z_j)
  Eigen::Matrix3d innovation_covariance = Eigen::Matrix3d::Zero();  // Q_j
};

// Eq. 20 for landmark covariance sigma (3x3, of [x, y, s]) and measurement noise q.
PoleLikelihood PoleWeight(const PoleMeasurement& z, const PredictedPole& predicted, const Eigen::Matrix3d& sigma,
                          const Eigen::Matrix3d& q);

}  // namespace sws::localization
