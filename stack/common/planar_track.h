// A time series of planar poses (map_from_base), linearly interpolated between samples (the
// heading along the shorter arc) and clamped outside them: an odometry track, a ground-truth one.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "stack/common/angle.h"
#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"

namespace sws {

class PlanarTrack {
 public:
  void Add(Time t, const Rigid2d& pose) { samples_.push_back({t, pose}); }  // in time order
  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  Time front_time() const { return samples_.front().first; }
  Time back_time() const { return samples_.back().first; }
  const std::vector<std::pair<Time, Rigid2d>>& samples() const { return samples_; }

  Rigid2d At(Time t) const {
    const auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                                     [](const std::pair<Time, Rigid2d>& s, Time x) { return s.first < x; });
    if (it == samples_.begin()) return samples_.front().second;
    if (it == samples_.end()) return samples_.back().second;
    const auto& [tb, b] = *it;
    const auto& [ta, a] = *(it - 1);
    const double f = (t - ta).seconds() / std::max(1e-12, (tb - ta).seconds());
    return Rigid2d(a.translation() + f * (b.translation() - a.translation()), a.rotation() + f * WrapAngle(b.rotation() - a.rotation()));
  }

 private:
  std::vector<std::pair<Time, Rigid2d>> samples_;
};

}  // namespace sws
