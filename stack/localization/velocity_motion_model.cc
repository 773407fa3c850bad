#include "stack/localization/velocity_motion_model.h"

#include <cmath>

#include "stack/common/angle.h"

namespace sws::localization {

Rigid2d DriveArc(const Rigid2d& pose, double v_mps, double omega_radps, double dt_s) {
  const double theta = pose.rotation();
  const Eigen::Vector2d& p = pose.translation();
  if (std::abs(omega_radps) < 1e-9) {
    return Rigid2d(p + v_mps * dt_s * Eigen::Vector2d(std::cos(theta), std::sin(theta)), theta);
  }
  const double r = v_mps / omega_radps, turned = theta + omega_radps * dt_s;
  return Rigid2d(p + r * Eigen::Vector2d(std::sin(turned) - std::sin(theta), std::cos(theta) - std::cos(turned)), turned);
}

Eigen::Vector2d VelocityMotionModel::ControlVariance(double v, double w, double dt_s) const {
  const Eigen::Vector2d per_period(config_.a1 * v * v + config_.a2 * w * w, config_.a3 * v * v + config_.a4 * w * w);
  if (config_.noise_period_s <= 0.0) return per_period;
  return per_period * (config_.noise_period_s / std::max(dt_s, 1e-6));
}

Eigen::Matrix3d VelocityMotionModel::Propagate(const Rigid2d& pose, double v, double w, double dt_s,
                                               const Eigen::Matrix3d& covariance) const {
  // Central differences of DriveArc (the arc has a removable singularity at w = 0).
  const auto arc = [&](const Eigen::Vector3d& x, double vv, double ww) {
    const Rigid2d p = DriveArc(Rigid2d(x.head<2>(), x(2)), vv, ww, dt_s);
    return Eigen::Vector3d(p.translation().x(), p.translation().y(), p.rotation());
  };
  const Eigen::Vector3d at(pose.translation().x(), pose.translation().y(), pose.rotation());
  const double h = 1e-6;
  const auto difference = [h](Eigen::Vector3d d) {
    d(2) = WrapAngle(d(2));
    return d / (2 * h);
  };
  Eigen::Matrix3d g;
  for (int i = 0; i < 3; ++i) g.col(i) = difference(arc(at + Eigen::Vector3d::Unit(i) * h, v, w) - arc(at - Eigen::Vector3d::Unit(i) * h, v, w));
  Eigen::Matrix<double, 3, 2> jv;
  jv.col(0) = difference(arc(at, v + h, w) - arc(at, v - h, w));
  jv.col(1) = difference(arc(at, v, w + h) - arc(at, v, w - h));
  const Eigen::Matrix2d m = ControlVariance(v, w, dt_s).asDiagonal();
  return g * covariance * g.transpose() + jv * m * jv.transpose();
}

Rigid2d VelocityMotionModel::Sample(const Rigid2d& pose, double v, double w, double dt_s, RandomStream& random) const {
  const Eigen::Vector2d var = ControlVariance(v, w, dt_s);
  return DriveArc(pose, v + std::sqrt(var(0)) * random.Normal(), w + std::sqrt(var(1)) * random.Normal(), dt_s);
}

}  // namespace sws::localization
