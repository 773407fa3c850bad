#include "sim/plot/plot_axis.h"

#include <cmath>
#include <cstdio>

namespace sws::sim {

PlotAxis NiceAxis(double lo, double hi, int max_ticks, bool keep_lo, bool keep_hi) {
  const double tolerance = 1e-9;
  for (int exponent = static_cast<int>(std::floor(std::log10(hi - lo))) - 2;; ++exponent) {
    for (const double mantissa : {1.0, 2.0, 2.5, 5.0}) {
      const double step = mantissa * std::pow(10.0, exponent);
      PlotAxis axis;
      axis.lo = keep_lo ? lo : std::floor(lo / step + tolerance) * step;
      axis.hi = keep_hi ? hi : std::ceil(hi / step - tolerance) * step;
      const double first = std::ceil(axis.lo / step - tolerance);
      const double last = std::floor(axis.hi / step + tolerance);
      if (last - first + 1 > max_ticks) continue;
      axis.step = step;
      for (double k = first; k <= last; ++k) axis.ticks.push_back(k * step);
      return axis;
    }
  }
}

int DecimalsFor(double step) {
  int decimals = 0;
  for (double scaled = step; decimals < 12; scaled *= 10.0, ++decimals) {
    if (std::abs(scaled - std::round(scaled)) <= 1e-6 * scaled) break;
  }
  return decimals;
}

std::string FormatValue(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value == 0.0 ? 0.0 : value);
  return text;
}

}  // namespace sws::sim
