#include "stack/localization/bicycle_model.h"

#include <cmath>

#include "stack/common/error.h"

namespace sws::localization {

namespace {

// f(a) = sin(a)/a and g(a) = (1 - cos a)/a with their derivatives; series near a = 0, where the
// closed forms lose precision.
struct ArcTerms {
  double f, df, g, dg;
};

ArcTerms Arc(double a) {
  if (std::abs(a) < 1e-4) {
    const double a2 = a * a;
    return {1.0 - a2 / 6.0, -a / 3.0, a / 2.0 - a * a2 / 24.0, 0.5 - a2 / 8.0};
  }
  const double s = std::sin(a), c = std::cos(a);
  return {s / a, (a * c - s) / (a * a), (1.0 - c) / a, (a * s - (1.0 - c)) / (a * a)};
}

}  // namespace

BicycleModel::BicycleModel(const BicycleModelConfig& config) : config_(config) {
  SWS_CHECK(config_.wheelbase_m > 0.0, "wheelbase must be positive");
}

double BicycleModel::CentreSpeed(double encoder_speed_mps, double steering_rad) const {
  const double denominator = 1.0 - std::tan(steering_rad) * config_.encoder_offset_m / config_.wheelbase_m;
  SWS_CHECK(denominator > 0.05, "steering angle too large for the encoder-offset correction");
  return encoder_speed_mps / denominator;
}

double BicycleModel::YawRate(double encoder_speed_mps, double steering_rad) const {
  return CentreSpeed(encoder_speed_mps, steering_rad) * std::tan(steering_rad) / config_.wheelbase_m;
}

Eigen::Vector3d BicycleModel::Delta(double encoder_speed_mps, double steering_rad, double dt_s) const {
  const double arc_length = CentreSpeed(encoder_speed_mps, steering_rad) * dt_s;  // s
  const double curvature = std::tan(steering_rad) / config_.wheelbase_m;           // k
  const double turn = arc_length * curvature;                                      // a = s k
  const ArcTerms t = Arc(turn);
  return {arc_length * t.f, arc_length * t.g, turn};
}

Eigen::Matrix<double, 3, 2> BicycleModel::InputJacobian(double encoder_speed_mps, double steering_rad,
                                                         double dt_s) const {
  const double L = config_.wheelbase_m, H = config_.encoder_offset_m;
  const double tan_steer = std::tan(steering_rad);
  const double k = tan_steer / L;
  const double dk_dsteer = (1.0 + tan_steer * tan_steer) / L;
  const double denominator = 1.0 - H * k;
  const double vc = CentreSpeed(encoder_speed_mps, steering_rad);
  const double s = vc * dt_s;
  const ArcTerms t = Arc(s * k);
  // Chain rule through s = vc dt and a = s k.
  const double ds_dv = dt_s / denominator;
  const double ds_dsteer = dt_s * encoder_speed_mps * H * dk_dsteer / (denominator * denominator);
  const double da_dv = k * ds_dv;
  const double da_dsteer = k * ds_dsteer + s * dk_dsteer;
  Eigen::Matrix<double, 3, 2> j;
  j << ds_dv * t.f + s * t.df * da_dv, ds_dsteer * t.f + s * t.df * da_dsteer,  //
      ds_dv * t.g + s * t.dg * da_dv, ds_dsteer * t.g + s * t.dg * da_dsteer,   //
      da_dv, da_dsteer;
  return j;
}

BicycleIncrement BicycleModel::Increment(double encoder_speed_mps, double steering_rad, Duration dt) const {
  SWS_CHECK(dt >= Duration(), "odometry step with negative dt");
  const double dt_s = dt.seconds();
  const Eigen::Vector3d d = Delta(encoder_speed_mps, steering_rad, dt_s);
  const Eigen::Matrix<double, 3, 2> j = InputJacobian(encoder_speed_mps, steering_rad, dt_s);
  const Eigen::Vector2d sigma(config_.sigma_speed_mps, config_.sigma_steering_rad);
  BicycleIncrement out;
  out.previous_from_current = Rigid2d(d.x(), d.y(), d.z());
  out.covariance = j * sigma.cwiseAbs2().asDiagonal() * j.transpose();
  return out;
}

}  // namespace sws::localization
