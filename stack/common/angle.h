// Angle helpers. Angles are radians, wrapped to (-pi, pi].
#pragma once

#include <cmath>
#include <numbers>

namespace sws {

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double w = std::fmod(a + std::numbers::pi, kTwoPi);
  if (w <= 0.0) w += kTwoPi;
  return w - std::numbers::pi;
}

// Smallest signed difference a - b, wrapped to (-pi, pi].
inline double AngleDifference(double a, double b) { return WrapAngle(a - b); }

constexpr double DegreesToRadians(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double RadiansToDegrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace sws
