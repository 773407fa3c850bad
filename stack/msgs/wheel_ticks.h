// Cumulative quadrature encoder counts of the two measured wheels.
#pragma once

#include <cstdint>

#include "stack/common/time.h"

namespace sws::msgs {

struct WheelTicks {
  Time stamp;
  int64_t left_ticks = 0;   // cumulative counts, forward positive
  int64_t right_ticks = 0;
  int32_t ticks_per_revolution = 0;  // counts per wheel revolution (4 x CPR for quadrature)
};

}  // namespace sws::msgs
