// Odometry of a car-like (Ackermann) vehicle as a bicycle model about the rear-axle centre, with
// a speed encoder on a rear wheel off the centreline, as on the ACFR Ute: the axle-centre speed
// is vc = ve / (1 - tan(steer) * H / L) and the yaw rate vc * tan(steer) / L. Over one step the
// speed and steering are held constant, so the centre drives an exact circular arc.
#pragma once

#include <Eigen/Core>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"

namespace sws::localization {

struct BicycleModelConfig {
  double wheelbase_m = 2.83;        // L: front to rear axle (the Ute)
  double encoder_offset_m = 0.76;   // H: lateral offset of the encoder wheel from the axle centre, left positive
  // 1-sigma noise of the inputs over a step (the ACFR reference EKF's: sigma_v 0.7 m/s, 7 deg).
  double sigma_speed_mps = 0.7;
  double sigma_steering_rad = 0.12217304763960307;  // 7 deg

  template <class A>
  void Visit(A& a) {
    a("wheelbase_m", wheelbase_m, {0.1, 20.0});
    a("encoder_offset_m", encoder_offset_m, {-5.0, 5.0});
    a("sigma_speed_mps", sigma_speed_mps, {0.0, 10.0});
    a("sigma_steering_rad", sigma_steering_rad, {0.0, 1.0});
  }
};

// One odometry step: the rear-axle centre's pose at the end of the step in its pose at the start
// (x forward, y left, heading counter-clockwise), and the 3x3 covariance of (x, y, heading).
struct BicycleIncrement {
  Rigid2d previous_from_current;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

class BicycleModel {
 public:
  explicit BicycleModel(const BicycleModelConfig& config = {});

  // Axle-centre speed (m/s) from the encoder speed. Requires |tan(steer) * H / L| < 0.95 (steer
  // below about 73 deg on the Ute); checked.
  double CentreSpeed(double encoder_speed_mps, double steering_rad) const;
  // Yaw rate (rad/s), counter-clockwise positive.
  double YawRate(double encoder_speed_mps, double steering_rad) const;

  // The step for inputs held over dt (dt >= 0), covariance = J diag(sigma_v^2, sigma_steer^2) J^T.
  BicycleIncrement Increment(double encoder_speed_mps, double steering_rad, Duration dt) const;

  // (dx, dy, dheading) of the step and its Jacobian with respect to (encoder speed, steering);
  // public so tests can check them against numerical differentiation.
  Eigen::Vector3d Delta(double encoder_speed_mps, double steering_rad, double dt_s) const;
  Eigen::Matrix<double, 3, 2> InputJacobian(double encoder_speed_mps, double steering_rad, double dt_s) const;

  const BicycleModelConfig& config() const { return config_; }

 private:
  BicycleModelConfig config_;
};

}  // namespace sws::localization
