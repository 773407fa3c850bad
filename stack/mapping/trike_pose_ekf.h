// The Mapping Trike's pose EKF (paper section 4.2.1, Eq. 1-8): state (x, y, z, yaw alpha,
// pitch beta) in the map frame; prediction from the encoders' linear and angular displacements
// (Eq. 1-4), and separate measurement updates for GPS positions with the receiver's covariance
// (Eq. 5-6) and for the IMU's attitude, yaw and pitch (Eq. 7-8).
#pragma once

#include <Eigen/Core>

#include "stack/common/config.h"

namespace sws::mapping {

struct TrikePoseEkfConfig {
  // Q of Eq. 2: standard deviations of the displacements, growing with their size.
  double linear_sigma_m = 0.002;              // per step, floor
  double linear_sigma_per_m = 0.01;           // per metre travelled
  double angular_sigma_rad = 0.0005;          // per step, floor
  double angular_sigma_per_rad = 0.02;        // per radian turned
  double angular_sigma_per_m = 0.002;         // per metre travelled (slip, uneven ground)
  // Eq. 1 holds pitch constant, so without process noise on it the filter would stop listening
  // to the attitude updates once the grade changes: pitch follows a random walk per metre.
  double pitch_sigma_per_sqrt_m = 0.01;

  template <class A>
  void Visit(A& a) {
    a("linear_sigma_m", linear_sigma_m, {0.0, 1.0});
    a("linear_sigma_per_m", linear_sigma_per_m, {0.0, 1.0});
    a("angular_sigma_rad", angular_sigma_rad, {0.0, 1.0});
    a("angular_sigma_per_rad", angular_sigma_per_rad, {0.0, 1.0});
    a("angular_sigma_per_m", angular_sigma_per_m, {0.0, 1.0});
    a("pitch_sigma_per_sqrt_m", pitch_sigma_per_sqrt_m, {0.0, 1.0});
  }
};

class TrikePoseEkf {
 public:
  using State = Eigen::Matrix<double, 5, 1>;      // x, y, z (m), alpha, beta (rad)
  using Covariance = Eigen::Matrix<double, 5, 5>;

  TrikePoseEkf(const State& initial, const Covariance& initial_covariance, const TrikePoseEkfConfig& config = {});

  // Eq. 1-4: dl (m) and da (rad) are the displacements since the last prediction.
  void Predict(double dl_m, double da_rad);
  // Eq. 5-6: a GPS position (map frame, m) with its 2x2 covariance.
  void UpdateGps(const Eigen::Vector2d& xy_m, const Eigen::Matrix2d& covariance);
  // Eq. 7-8: measured yaw and pitch (rad) with their 2x2 covariance.
  void UpdateAttitude(const Eigen::Vector2d& yaw_pitch_rad, const Eigen::Matrix2d& covariance);

  const State& state() const { return x_; }
  const Covariance& covariance() const { return p_; }

  // The motion model of Eq. 1 and its Jacobians (Eq. 3 with respect to the state, Eq. 4 with
  // respect to (dl, da)); public so tests can check them against numerical differentiation.
  static State Motion(const State& x, double dl, double da);
  static Covariance StateJacobian(const State& x, double dl);
  static Eigen::Matrix<double, 5, 2> InputJacobian(const State& x);

 private:
  TrikePoseEkfConfig config_;
  State x_;
  Covariance p_;
};

}  // namespace sws::mapping
