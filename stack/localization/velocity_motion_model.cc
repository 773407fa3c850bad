#include "stack/localization/velocity_motion_model.h"

#include <cmath>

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

Eigen::Vector2d VelocityMotionModel::ControlVariance(double v, double w) const {
  return {config_.a1 * v * v + config_.a2 * w * w, config_.a3 * v * v + config_.a4 * w * w};
}

Rigid2d VelocityMotionModel::Sample(const Rigid2d& pose, double v, double w, double dt_s, RandomStream& random) const {
  const Eigen::Vector2d var = ControlVariance(v, w);
  return DriveArc(pose, v + std::sqrt(var(0)) * random.Normal(), w + std::sqrt(var(1)) * random.Normal(), dt_s);
}

}  // namespace sws::localization
