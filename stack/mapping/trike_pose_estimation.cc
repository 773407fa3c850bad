#include "stack/mapping/trike_pose_estimation.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <optional>

#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::mapping {

Eigen::Vector2d YawPitch(const Eigen::Quaterniond& map_from_body) {
  const Eigen::Vector3d f = map_from_body * Eigen::Vector3d::UnitX();
  return {std::atan2(f.y(), f.x()), std::atan2(f.z(), std::hypot(f.x(), f.y()))};
}

double Roll(const Eigen::Quaterniond& map_from_body) {
  const Eigen::Matrix3d r = map_from_body.toRotationMatrix();
  return std::atan2(r(2, 1), r(2, 2));
}

TrikePoseEstimate EstimateTrikePoses(const io::Recording& log, const TrikeGeometry& geometry,
                                     const TrikePoseEstimationConfig& config, const TrikeStreams& streams,
                                     std::vector<PositionFix> fixes) {
  std::sort(fixes.begin(), fixes.end(), [](const PositionFix& a, const PositionFix& b) { return a.stamp < b.stamp; });
  size_t next_fix = 0;
  const MapFrame frame(geometry.origin);
  const Eigen::Quaterniond imu_from_base = geometry.BaseFromSensor(streams.imu).rotation().conjugate();
  const Eigen::Vector2d antenna_xy = geometry.base_from_gps_antenna.head<2>();

  std::optional<TrikePoseEkf> ekf;
  std::optional<msgs::WheelTicks> last_ticks;
  std::optional<msgs::Imu> last_attitude;
  std::optional<Time> last_attitude_update;
  TrikePoseEstimate out;
  std::vector<PoseSample> samples;
  // Per sample, what the smoother needs: the Jacobian into it and its predicted state.
  struct PredictionRecord {
    TrikePoseEkf::Covariance jacobian;
    TrikePoseEkf::State predicted_state;
    TrikePoseEkf::Covariance predicted_covariance;
  };
  std::vector<PredictionRecord> smoother;
  samples.reserve(static_cast<size_t>(log.Stream(streams.wheel_ticks).count));

  io::LogCursor cursor = log.Merge({streams.wheel_ticks, streams.imu, streams.gps});
  while (std::optional<io::LogRecord> r = cursor.Next()) {
    for (; next_fix < fixes.size() && fixes[next_fix].stamp <= r->stamp(); ++next_fix) {
      if (ekf) ekf->UpdateGps(fixes[next_fix].base_xy_m, fixes[next_fix].covariance);
    }
    if (const auto* ticks = std::get_if<msgs::WheelTicks>(&r->message)) {
      if (ekf && last_ticks) {
        const WheelStep step = EncoderStep(*last_ticks, *ticks, geometry);
        const double dl = step.distance_m;
        if (!samples.empty()) {  // the previous sample has had all its updates: filtered
          samples.back().state = ekf->state();
          samples.back().covariance = ekf->covariance();
        }
        const TrikePoseEkf::Covariance f = TrikePoseEkf::StateJacobian(ekf->state(), dl);
        ekf->Predict(dl, step.turn_rad);
        ++out.predictions;
        samples.push_back({ticks->stamp, ekf->state(), ekf->covariance(),
                           last_attitude ? Roll(last_attitude->orientation * imu_from_base) : 0.0});
        if (config.smooth) smoother.push_back({f, ekf->state(), ekf->covariance()});
      }
      last_ticks = *ticks;
    } else if (const auto* imu = std::get_if<msgs::Imu>(&r->message)) {
      if (!imu->has_orientation) continue;
      last_attitude = *imu;
      if (!ekf || config.attitude_rate_hz <= 0.0) continue;
      if (last_attitude_update && (imu->stamp - *last_attitude_update).seconds() < 1.0 / config.attitude_rate_hz) continue;
      last_attitude_update = imu->stamp;
      Eigen::Vector2d yaw_pitch = YawPitch(imu->orientation * imu_from_base);
      // Without IMU yaw the measurement repeats the filter's own yaw with a huge variance.
      if (!config.use_imu_yaw) yaw_pitch(0) = ekf->state()(3);
      const Eigen::Vector2d sigma(config.use_imu_yaw ? std::max(1e-4, imu->orientation_sigma_rad.z()) : 1e3,
                                  std::max(1e-4, imu->orientation_sigma_rad.y()));
      ekf->UpdateAttitude(yaw_pitch, sigma.cwiseAbs2().asDiagonal());
      ++out.attitude_updates;
    } else if (const auto* fix = std::get_if<msgs::GpsFix>(&r->message)) {
      if (!fix->valid) continue;
      const Eigen::Vector2d antenna = frame.ToMap({fix->latitude_deg, fix->longitude_deg});
      const Eigen::Matrix2d covariance =
          fix->covariance_enu_m2.topLeftCorner<2, 2>() * (config.gps_sigma_scale * config.gps_sigma_scale);
      if (!ekf) {
        // Start at the first fix, heading from the IMU (the 3DM-GX3 reports attitude).
        TrikePoseEkf::State x = TrikePoseEkf::State::Zero();
        const Eigen::Vector2d yaw_pitch = last_attitude ? YawPitch(last_attitude->orientation * imu_from_base)
                                                        : Eigen::Vector2d::Zero();
        x(3) = yaw_pitch(0);
        x(4) = yaw_pitch(1);
        x.head<2>() = antenna - Eigen::Rotation2Dd(x(3)) * antenna_xy;
        x(2) = fix->altitude_m - geometry.origin.altitude_m - geometry.base_from_gps_antenna.z();
        TrikePoseEkf::Covariance p = TrikePoseEkf::Covariance::Zero();
        p(0, 0) = p(1, 1) = std::pow(config.initial_position_sigma_m, 2);
        p(2, 2) = std::pow(config.initial_position_sigma_m, 2);
        p(3, 3) = std::pow(last_attitude ? config.initial_heading_sigma_rad : M_PI, 2);
        p(4, 4) = std::pow(0.05, 2);
        ekf.emplace(x, p, config.ekf);
        continue;
      }
      // The receiver measures its antenna: move the fix to base_link with the current heading.
      const Eigen::Vector2d base = antenna - Eigen::Rotation2Dd(ekf->state()(3)) * antenna_xy;
      ekf->UpdateGps(base, covariance);
      ++out.gps_updates;
    }
  }
  if (!ekf) throw InputError(log.name() + ": stream '" + streams.gps + "' has no valid fix; the map frame cannot be anchored");
  if (!samples.empty()) {
    samples.back().state = ekf->state();
    samples.back().covariance = ekf->covariance();
  }
  if (samples.size() < 2) throw InputError(log.name() + ": stream '" + streams.wheel_ticks + "' has fewer than two messages after the first GPS fix");
  if (config.smooth) {
    // Rauch-Tung-Striebel: x_s(k) = x_f(k) + C (x_s(k+1) - x_p(k+1)), C = P_f(k) F' P_p(k+1)^-1.
    for (size_t k = samples.size() - 1; k-- > 0;) {
      const PredictionRecord& next = smoother[k + 1];
      const TrikePoseEkf::Covariance c =
          next.predicted_covariance.ldlt().solve(next.jacobian * samples[k].covariance).transpose();
      TrikePoseEkf::State dx = samples[k + 1].state - next.predicted_state;
      dx(3) = WrapAngle(dx(3));
      samples[k].state += c * dx;
      samples[k].state(3) = WrapAngle(samples[k].state(3));
      samples[k].covariance += c * (samples[k + 1].covariance - next.predicted_covariance) * c.transpose();
    }
  }
  out.track = PoseTrack(std::move(samples));
  return out;
}

}  // namespace sws::mapping
