#include "stack/mapping/trike_pose_ekf.h"

#include <Eigen/LU>
#include <cmath>

#include "stack/common/angle.h"

namespace sws::mapping {

TrikePoseEkf::TrikePoseEkf(const State& initial, const Covariance& initial_covariance, const TrikePoseEkfConfig& config)
    : config_(config), x_(initial), p_(initial_covariance) {}

TrikePoseEkf::State TrikePoseEkf::Motion(const State& x, double dl, double da) {
  const double a = x(3), b = x(4);
  State out = x;
  out(0) += std::cos(a) * std::cos(b) * dl;  // Eq. 1
  out(1) += std::sin(a) * std::cos(b) * dl;
  out(2) += std::sin(b) * dl;
  out(3) = WrapAngle(a + da);
  return out;
}

TrikePoseEkf::Covariance TrikePoseEkf::StateJacobian(const State& x, double dl) {
  const double a = x(3), b = x(4);
  Covariance j = Covariance::Identity();  // Eq. 3
  j(0, 3) = -dl * std::sin(a) * std::cos(b);
  j(0, 4) = -dl * std::cos(a) * std::sin(b);
  j(1, 3) = dl * std::cos(a) * std::cos(b);
  j(1, 4) = -dl * std::sin(a) * std::sin(b);
  j(2, 4) = dl * std::cos(b);
  return j;
}

Eigen::Matrix<double, 5, 2> TrikePoseEkf::InputJacobian(const State& x) {
  const double a = x(3), b = x(4);
  Eigen::Matrix<double, 5, 2> j = Eigen::Matrix<double, 5, 2>::Zero();  // Eq. 4
  j(0, 0) = std::cos(a) * std::cos(b);
  j(1, 0) = std::sin(a) * std::cos(b);
  j(2, 0) = std::sin(b);
  j(3, 1) = 1.0;
  return j;
}

void TrikePoseEkf::Predict(double dl, double da) {
  const double sl = config_.linear_sigma_m + config_.linear_sigma_per_m * std::abs(dl);
  const double sa = config_.angular_sigma_rad + config_.angular_sigma_per_rad * std::abs(da) +
                    config_.angular_sigma_per_m * std::abs(dl);
  const Eigen::Matrix2d q = Eigen::Vector2d(sl * sl, sa * sa).asDiagonal();
  const Covariance js = StateJacobian(x_, dl);
  const Eigen::Matrix<double, 5, 2> jm = InputJacobian(x_);
  x_ = Motion(x_, dl, da);
  p_ = js * p_ * js.transpose() + jm * q * jm.transpose();  // Eq. 2
  p_(4, 4) += config_.pitch_sigma_per_sqrt_m * config_.pitch_sigma_per_sqrt_m * std::abs(dl);
}

namespace {

// One linear Kalman update on the rows `rows` of the state (Eq. 5 and Eq. 7 share this form);
// `angle` marks rows whose innovation is an angle to wrap.
template <int N>
void KalmanUpdate(TrikePoseEkf::State& x, TrikePoseEkf::Covariance& p, const Eigen::Matrix<double, N, 5>& h,
                  const Eigen::Matrix<double, N, 1>& z, const Eigen::Matrix<double, N, N>& r, const bool (&angle)[N]) {
  Eigen::Matrix<double, N, 1> innovation = z - h * x;
  for (int i = 0; i < N; ++i) {
    if (angle[i]) innovation(i) = WrapAngle(innovation(i));
  }
  const Eigen::Matrix<double, N, N> s = h * p * h.transpose() + r;
  const Eigen::Matrix<double, 5, N> k = p * h.transpose() * s.inverse();
  x += k * innovation;
  x(3) = WrapAngle(x(3));
  // Joseph form: stays symmetric and positive definite under rounding.
  const TrikePoseEkf::Covariance i_kh = TrikePoseEkf::Covariance::Identity() - k * h;
  p = i_kh * p * i_kh.transpose() + k * r * k.transpose();
}

}  // namespace

void TrikePoseEkf::UpdateGps(const Eigen::Vector2d& xy, const Eigen::Matrix2d& r) {
  Eigen::Matrix<double, 2, 5> h = Eigen::Matrix<double, 2, 5>::Zero();  // Eq. 6
  h(0, 0) = 1;
  h(1, 1) = 1;
  const bool angle[2] = {false, false};
  KalmanUpdate<2>(x_, p_, h, xy, r, angle);
}

void TrikePoseEkf::UpdateAttitude(const Eigen::Vector2d& yaw_pitch, const Eigen::Matrix2d& r) {
  Eigen::Matrix<double, 2, 5> h = Eigen::Matrix<double, 2, 5>::Zero();  // Eq. 8
  h(0, 3) = 1;
  h(1, 4) = 1;
  const bool angle[2] = {true, true};
  KalmanUpdate<2>(x_, p_, h, yaw_pitch, r, angle);
}

}  // namespace sws::mapping
