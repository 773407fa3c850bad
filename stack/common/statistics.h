// Order statistics of samples.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace sws {

// The q-quantile (0..1) by linear interpolation between order statistics (numpy's default); NaN
// for no samples.
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(at));
  const size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (at - static_cast<double>(i)) * (v[j] - v[i]);
}

inline double Median(std::vector<double> v) { return Quantile(std::move(v), 0.5); }

// sqrt(mean(v^2)); NaN for no samples.
inline double RootMeanSquare(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

// The mean; 0 for no samples.
inline double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The sample standard deviation (n - 1); 0 for fewer than two samples.
inline double StandardDeviation(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return v.size() > 1 ? std::sqrt(s / static_cast<double>(v.size() - 1)) : 0.0;
}

}  // namespace sws
