#include "stack/localization/ekf_localization.h"

#include <Eigen/LU>
#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/error.h"

namespace sws::localization {

namespace {

Eigen::Vector3d AsVector(const Rigid2d& p) { return {p.translation().x(), p.translation().y(), p.rotation()}; }

}  // namespace

EkfLocalization::EkfLocalization(const std::vector<MapLandmark>& map, const VelocityMotionModelConfig& motion,
                                 double range_sigma_m, double bearing_sigma_rad)
    : motion_(motion) {
  for (const MapLandmark& l : map) landmarks_.emplace(l.id, l.mean.head<2>());
  q_ = Eigen::Vector2d(range_sigma_m * range_sigma_m, bearing_sigma_rad * bearing_sigma_rad).asDiagonal();
}

void EkfLocalization::Initialize(const Rigid2d& pose, const Eigen::Matrix3d& covariance) {
  mean_ = AsVector(pose);
  covariance_ = covariance;
}

void EkfLocalization::Predict(double v_mps, double omega_radps, double dt_s) {
  const Rigid2d from = pose();
  covariance_ = motion_.Propagate(from, v_mps, omega_radps, dt_s, covariance_);
  mean_ = AsVector(DriveArc(from, v_mps, omega_radps, dt_s));
  mean_(2) = WrapAngle(mean_(2));
}

int EkfLocalization::Update(const std::vector<PoleMeasurement>& observations, const Rigid2d& base_from_sensor,
                            const std::vector<int>& landmark_ids) {
  SWS_CHECK(landmark_ids.size() == observations.size(), "one landmark id per observation");
  int used = 0;
  for (size_t i = 0; i < observations.size(); ++i) {
    const auto it = landmark_ids[i] >= 0 ? landmarks_.find(landmark_ids[i]) : landmarks_.end();
    if (it == landmarks_.end()) continue;
    const Eigen::Vector3d landmark(it->second.x(), it->second.y(), 0.0);
    const Eigen::Vector2d z_hat = PredictPole(pose() * base_from_sensor, landmark).z.head<2>();
    const Eigen::Matrix<double, 2, 3> hx = PoleJacobianInPose(pose(), base_from_sensor, landmark).topRows<2>();  // d z / d pose
    const Eigen::Matrix2d s = hx * covariance_ * hx.transpose() + q_;
    const Eigen::Matrix<double, 3, 2> gain = covariance_ * hx.transpose() * s.inverse();
    const Eigen::Vector2d innovation(observations[i](0) - z_hat(0), WrapAngle(observations[i](1) - z_hat(1)));
    mean_ += gain * innovation;
    mean_(2) = WrapAngle(mean_(2));
    covariance_ = (Eigen::Matrix3d::Identity() - gain * hx) * covariance_;
    covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
    ++used;
  }
  return used;
}

}  // namespace sws::localization
