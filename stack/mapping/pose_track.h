// A time series of trike pose estimates (the state and covariance of TrikePoseEkf, Eq. 1-8),
// sampled at the encoder rate, with interpolation between samples.
#pragma once

#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"
#include "stack/mapping/trike_pose_ekf.h"

namespace sws::mapping {

struct PoseSample {
  Time stamp;
  TrikePoseEkf::State state;            // x, y, z (m), yaw alpha, pitch beta (rad; beta > 0 nose up)
  TrikePoseEkf::Covariance covariance;
  // Roll is not in the EKF (section 4.2.1: minimal on flat sidewalks); where sidewalks slope
  // across, the IMU's roll is applied when scans are registered.
  double roll_rad = 0.0;

  // The 3D pose of base_link in the map frame.
  Rigid3d MapFromBase() const;
  // The 2D projection (x, y, yaw) used by Eq. 9-13, and its 3x3 covariance.
  Rigid2d MapFromBase2d() const { return Rigid2d(state(0), state(1), state(3)); }
  Eigen::Matrix3d Covariance2d() const;
};

class PoseTrack {
 public:
  PoseTrack() = default;
  explicit PoseTrack(std::vector<PoseSample> samples);  // in time order

  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  const std::vector<PoseSample>& samples() const { return samples_; }
  Time start() const { return samples_.front().stamp; }
  Time end() const { return samples_.back().stamp; }
  bool Covers(Time t) const { return !samples_.empty() && t >= start() && t <= end(); }

  // Linear interpolation (yaw along the shorter arc); clamps outside [start, end]. The
  // covariance is the nearer sample's.
  PoseSample At(Time t) const;
  // Path length of the xy track (m).
  double LengthM() const;

 private:
  std::vector<PoseSample> samples_;
};

}  // namespace sws::mapping
