// Dead reckoning of a car-like vehicle: one wheel encoder's speed and the steering angle (the
// ACFR Ute's 40 Hz stream in the Victoria Park and Car Park sets).
#pragma once

#include "stack/common/time.h"

namespace sws::msgs {

struct SpeedSteering {
  Time stamp;
  double speed_mps = 0.0;     // as measured at the encoder wheel (not the axle centre), forward positive
  double steering_rad = 0.0;  // front-wheel steering angle, positive left (counter-clockwise)
};

}  // namespace sws::msgs
