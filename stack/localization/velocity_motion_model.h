// The particle filter's prediction (paper section 5.4): the sampling motion model of a
// differential-drive robot whose control (v, omega) is corrupted by additive Gaussian noise
// (Thrun, Burgard and Fox 2005, "sample_motion_model_velocity", without the final-rotation term):
//   v'     = v     + N(0, a1 v^2 + a2 omega^2)
//   omega' = omega + N(0, a3 v^2 + a4 omega^2)
// and the pose moves along the exact arc of (v', omega') for dt. The paper's a1..a4 (0.05, 0.01,
// 0.001, 0.1) exaggerate the true noise on purpose: a diverse particle set localizes better.
// Wheel slip is not that kind of noise: while a wheel spins (on a curb lip, at a sharp turn) the
// encoders over-count the distance, and while one bounces over a curb edge they under-count, for
// a second or two: an error correlated over many steps, which independent per-step noise
// averages away. During a slip (WheelGyroOdometry's OdometryStep::slipping) each particle drives at v (1 - rho) with its own slip ratio rho, drawn uniformly from
// [-max_slip_ratio, max_slip_ratio] when the slip begins and held until it ends.
#pragma once

#include <Eigen/Core>

#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"

namespace sws::localization {

struct VelocityMotionModelConfig {
  double a1 = 0.05;   // translational noise from translation (variance per (m/s)^2)
  double a2 = 0.01;   // translational noise from rotation (per (rad/s)^2)
  double a3 = 0.001;  // rotational noise from translation
  double a4 = 0.1;    // rotational noise from rotation
  double max_slip_ratio = 0.8;
  // 0: a1..a4 are per prediction step, whatever its length (the paper's). Otherwise they are for a
  // step of noise_period_s, and a step of dt has variance (noise_period_s / dt) times theirs, so
  // that the pose's spread over a stretch of time does not depend on how often it is predicted
  // (a range-bearing log interleaves odometry and sightings at their own rates).
  double noise_period_s = 0.0;

  template <class A>
  void Visit(A& a) {
    a("a1", a1, {0.0, 100.0});
    a("a2", a2, {0.0, 100.0});
    a("a3", a3, {0.0, 100.0});
    a("a4", a4, {0.0, 100.0});
    a("max_slip_ratio", max_slip_ratio, {0.0, 1.0});
    a("noise_period_s", noise_period_s, {0.0, 1e3});
  }
};

// The pose after driving at (v_mps, omega_radps) for dt_s from `pose` (map_from_base): an arc, or
// a straight line when omega is (near) zero.
Rigid2d DriveArc(const Rigid2d& pose, double v_mps, double omega_radps, double dt_s);

class VelocityMotionModel {
 public:
  explicit VelocityMotionModel(const VelocityMotionModelConfig& config = {}) : config_(config) {}

  // Variances of the noisy control (v', omega') for the commanded or measured (v, omega) over a
  // step of dt_s (see noise_period_s).
  Eigen::Vector2d ControlVariance(double v_mps, double omega_radps, double dt_s) const;
  // The covariance of the pose after dt_s from `pose` with `covariance`: carried through the arc's
  // Jacobians in the pose (G) and in the control (V), G C G' + V M V' with M the control variance.
  Eigen::Matrix3d Propagate(const Rigid2d& pose, double v_mps, double omega_radps, double dt_s,
                            const Eigen::Matrix3d& covariance) const;
  // One sample of the pose after dt_s.
  Rigid2d Sample(const Rigid2d& pose, double v_mps, double omega_radps, double dt_s, RandomStream& random) const;

  const VelocityMotionModelConfig& config() const { return config_; }

 private:
  VelocityMotionModelConfig config_;
};

}  // namespace sws::localization
