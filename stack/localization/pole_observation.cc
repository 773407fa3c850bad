#include "stack/localization/pole_observation.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "stack/common/angle.h"

namespace sws::localization {

bool SensorView::Sees(const Rigid2d& map_from_sensor, const Eigen::Vector3d& landmark) const {
  const PredictedPole p = PredictPole(map_from_sensor, landmark);
  return p.z(0) >= min_range_m && p.z(0) <= range_m && std::abs(p.z(1)) <= field_of_view_rad / 2;
}

PredictedPole PredictPole(const Rigid2d& map_from_sensor, const Eigen::Vector3d& landmark) {
  const Eigen::Vector2d d = landmark.head<2>() - map_from_sensor.translation();
  const double q = d.squaredNorm(), r = std::sqrt(q);
  PredictedPole p;
  p.z << r, WrapAngle(std::atan2(d.y(), d.x()) - map_from_sensor.rotation()), landmark(2);
  p.h << d.x() / r, d.y() / r, 0.0,  //
      -d.y() / q, d.x() / q, 0.0,    //
      0.0, 0.0, 1.0;
  return p;
}

Eigen::Vector2d SightedPoint(const Rigid2d& frame_from_sensor, const PoleMeasurement& z) {
  return frame_from_sensor * Eigen::Vector2d(z(0) * std::cos(z(1)), z(0) * std::sin(z(1)));
}

PoleMeasurement Innovation(const PoleMeasurement& z, const PoleMeasurement& z_hat) {
  PoleMeasurement v = z - z_hat;
  v(1) = WrapAngle(v(1));
  return v;
}

PoleLikelihood PoleWeight(const PoleMeasurement& z, const PredictedPole& predicted, const Eigen::Matrix3d& sigma,
                          const Eigen::Matrix3d& q) {
  PoleLikelihood out;
  out.innovation_covariance = predicted.h * sigma * predicted.h.transpose() + q;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(out.innovation_covariance);
  const PoleMeasurement v = Innovation(z, predicted.z);
  out.mahalanobis2 = v.dot(ldlt.solve(v));
  const double det = (2.0 * M_PI * out.innovation_covariance).determinant();
  out.weight = std::exp(-0.5 * out.mahalanobis2) / std::sqrt(det);
  return out;
}

Eigen::Matrix3d PoleJacobianInPose(const Rigid2d& map_from_base, const Rigid2d& base_from_sensor, const Eigen::Vector3d& landmark) {
  const Eigen::Vector3d at(map_from_base.translation().x(), map_from_base.translation().y(), map_from_base.rotation());
  const auto predict = [&](const Eigen::Vector3d& x) { return PredictPole(Rigid2d(x.head<2>(), x(2)) * base_from_sensor, landmark).z; };
  const double h = 1e-6;
  Eigen::Matrix3d jacobian;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(k) * h;
    jacobian.col(k) = Innovation(predict(at + e), predict(at - e)) / (2 * h);
  }
  return jacobian;
}

}  // namespace sws::localization
