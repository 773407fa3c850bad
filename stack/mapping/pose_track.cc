#include "stack/mapping/pose_track.h"

#include <algorithm>
#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/error.h"

namespace sws::mapping {

Rigid3d PoseSample::MapFromBase() const {
  // beta > 0 is nose up, which is a negative rotation about the body y axis (REP-103).
  return Rigid3d::FromRollPitchYaw(state.head<3>(), roll_rad, -state(4), state(3));
}

Eigen::Matrix3d PoseSample::Covariance2d() const {
  const int idx[3] = {0, 1, 3};
  Eigen::Matrix3d c;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = covariance(idx[i], idx[j]);
  return c;
}

PoseTrack::PoseTrack(std::vector<PoseSample> samples) : samples_(std::move(samples)) {
  for (size_t i = 1; i < samples_.size(); ++i) SWS_CHECK(samples_[i - 1].stamp <= samples_[i].stamp, "pose track out of order");
}

PoseSample PoseTrack::At(Time t) const {
  SWS_CHECK(!samples_.empty(), "empty pose track");
  if (t <= samples_.front().stamp) return samples_.front();
  if (t >= samples_.back().stamp) return samples_.back();
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](Time a, const PoseSample& s) { return a < s.stamp; });
  const PoseSample& b = *it;
  const PoseSample& a = *(it - 1);
  const double span = (b.stamp - a.stamp).seconds();
  const double f = span > 0 ? (t - a.stamp).seconds() / span : 0.0;
  PoseSample out = f < 0.5 ? a : b;
  out.stamp = t;
  out.state = a.state + f * (b.state - a.state);
  out.state(3) = WrapAngle(a.state(3) + f * WrapAngle(b.state(3) - a.state(3)));
  out.roll_rad = a.roll_rad + f * (b.roll_rad - a.roll_rad);
  return out;
}

double PoseTrack::LengthM() const {
  double length = 0.0;
  for (size_t i = 1; i < samples_.size(); ++i)
    length += (samples_[i].state.head<2>() - samples_[i - 1].state.head<2>()).norm();
  return length;
}

}  // namespace sws::mapping
