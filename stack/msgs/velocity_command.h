// A body velocity command for a differential-drive or tricycle base (REP-103 frames).
#pragma once

#include "stack/common/time.h"

namespace sws::msgs {

struct VelocityCommand {
  Time stamp;
  double linear_mps = 0.0;    // forward speed
  double angular_radps = 0.0; // yaw rate, counter-clockwise positive
};

}  // namespace sws::msgs
