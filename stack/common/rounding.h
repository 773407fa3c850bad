// Rounding for the numbers a result file records.
#pragma once

#include <cmath>

namespace sws {

// `value` to the nearest multiple of `step` (0.01 for centimetres, 1e-4 for a metric's digits).
inline double RoundTo(double value, double step) { return std::round(value / step) * step; }

}  // namespace sws
