// A GPS position fix with the receiver's own covariance (which may be optimistic).
#pragma once

#include <Eigen/Core>

#include "stack/common/time.h"

namespace sws::msgs {

struct GpsFix {
  Time stamp;
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
  Eigen::Matrix3d covariance_enu_m2 = Eigen::Matrix3d::Identity();  // as reported by the receiver
  bool valid = true;  // false: no fix
};

}  // namespace sws::msgs
