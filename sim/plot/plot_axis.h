// A "nice" plot axis shared by the software plots: ticks at multiples of 1, 2, 2.5 or 5 x 10^k,
// and tick labels with just the decimals the step needs.
#pragma once

#include <string>
#include <vector>

namespace sws::sim {

struct PlotAxis {
  double lo = 0, hi = 1;      // the axis range
  double step = 1;            // tick spacing
  std::vector<double> ticks;  // ascending
};

// The smallest step giving at most max_ticks ticks over [lo, hi] (lo < hi). An end not kept
// is widened to the tick at or beyond it; a kept end stays where it is.
PlotAxis NiceAxis(double lo, double hi, int max_ticks, bool keep_lo = false, bool keep_hi = false);

// Decimals needed to print multiples of `step` exactly (0.25 -> 2, 5 -> 0).
int DecimalsFor(double step);

// `value` with `decimals` decimals, never "-0".
std::string FormatValue(double value, int decimals);

}  // namespace sws::sim
