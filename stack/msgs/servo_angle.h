// The measured angle of a servo (the Dynamixel AX-12A that nods the chair's lidar).
#pragma once

#include "stack/common/time.h"

namespace sws::msgs {

struct ServoAngle {
  Time stamp;
  double angle_rad = 0.0;  // positive tilts the lidar's scan plane up
};

}  // namespace sws::msgs
