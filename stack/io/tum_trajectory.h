// Trajectories in the TUM format (one pose a line: timestamp_s x y z qx qy qz qw), as evo and the
// TUM RGB-D tools read them.
#pragma once

#include <string>
#include <vector>

#include "stack/common/rigid_transform.h"
#include "stack/common/time.h"

namespace sws::io {

struct StampedPose {
  Time stamp;
  Rigid3d pose;
};

// A planar pose at z = 0, turned by its heading about z.
inline StampedPose Planar(Time stamp, const Rigid2d& pose) {
  return {stamp, Rigid3d::FromRollPitchYaw({pose.translation().x(), pose.translation().y(), 0.0}, 0.0, 0.0, pose.rotation())};
}

// The file's text: a "# timestamp_s x_m y_m z_m qx qy qz qw (what)" header line, then a line a
// pose (seconds to the microsecond, metres to 0.1 mm, quaternions to 1e-9).
std::string TumTrajectory(const std::vector<StampedPose>& poses, const std::string& what);

}  // namespace sws::io
