// Pose estimation of the Mapping Trike over a whole log (paper section 4.2.1): the encoders drive
// the TrikePoseEkf prediction (Eq. 1-4), the IMU's attitude (yaw, pitch) and the GPS fixes with the
// receiver's covariance correct it (Eq. 5-8). The result is the pose track every later stage uses.
#pragma once

#include "stack/common/config.h"
#include "stack/io/recording.h"
#include "stack/mapping/pose_track.h"
#include "stack/mapping/trike_log.h"
#include "stack/mapping/trike_pose_ekf.h"

namespace sws::mapping {

struct TrikePoseEstimationConfig {
  TrikePoseEkfConfig ekf;
  double initial_position_sigma_m = 3.0;
  double initial_heading_sigma_rad = 0.05;
  // Multiplies the receiver's reported sigma. Under multipath it reports about a third of its
  // real error (measured on the simulated GPS: 1.9 m reported, 6 m RMS true), and the errors are
  // correlated over about 20 s, so 4 fixes a second are about one independent fix per 20 s:
  // 3 x sqrt(4 Hz x 20 s) = 27, rounded to 30. The GPS then sets where the trajectory starts and
  // its mean offset; the encoders its shape, and the anchors pin it down.
  double gps_sigma_scale = 30.0;
  // Attitude updates (Eq. 7-8) at most this often: the device's attitude errors are slow drifts,
  // not white noise, so 100 independent updates a second would make the filter overconfident.
  double attitude_rate_hz = 1.0;
  // false: yaw from the encoders (and GPS), pitch from the IMU. The 3DM-GX3's yaw drifts by up
  // to 0.2 rad over minutes (its reported sigma says so) while the encoders keep the heading to
  // a few mrad per corner, so the encoders are trusted with yaw by default.
  bool use_imu_yaw = false;
  // The map is built after the drive, so every pose can use every measurement: a Rauch-Tung-
  // Striebel pass backwards over the EKF's estimates (false: the forward filter alone).
  bool smooth = true;

  template <class A>
  void Visit(A& a) {
    a("ekf", ekf);
    a("initial_position_sigma_m", initial_position_sigma_m, {0.01, 100.0});
    a("initial_heading_sigma_rad", initial_heading_sigma_rad, {0.001, 3.2});
    a("gps_sigma_scale", gps_sigma_scale, {0.1, 10000.0});
    a("attitude_rate_hz", attitude_rate_hz, {0.0, 1000.0});
    a("use_imu_yaw", use_imu_yaw);
    a("smooth", smooth);
  }
};

// A position of base_link known from elsewhere at one instant (a tagged anchor seen by the side
// lidar then), applied like a GPS fix (Eq. 5-6) with its covariance.
struct PositionFix {
  Time stamp;
  Eigen::Vector2d base_xy_m = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

struct TrikePoseEstimate {
  PoseTrack track;
  int gps_updates = 0;
  int attitude_updates = 0;
  int predictions = 0;
};

// Throws InputError naming the log when it has no valid GPS fix or no encoder data.
TrikePoseEstimate EstimateTrikePoses(const io::Recording& log, const TrikeGeometry& geometry,
                                     const TrikePoseEstimationConfig& config = {}, const TrikeStreams& streams = {},
                                     std::vector<PositionFix> fixes = {});

// Yaw and pitch (beta > 0 nose up) of the body x axis under `map_from_body`.

Eigen::Vector2d YawPitch(const Eigen::Quaterniond& map_from_body);
// Roll about the body x axis (REP-103: positive rolls the left side up), Z-Y-X convention.
double Roll(const Eigen::Quaterniond& map_from_body);

}  // namespace sws::mapping
