// Ground-truth terrain: elevation(x, y) = base + fx(x) + fy(y), with fx and fy piecewise linear.
// Every rectangle between consecutive knots is therefore planar, which lets the ground be built
// from exact sloped boxes.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sws::worlds {

// A piecewise-linear function through (position, value) knots, constant beyond the ends.
class PiecewiseLinear {
 public:
  PiecewiseLinear() = default;
  // Knots must have strictly increasing positions.
  PiecewiseLinear(std::vector<double> positions, std::vector<double> values);
  double operator()(double s) const;
  double Slope(double s) const;
  const std::vector<double>& positions() const { return positions_; }

 private:
  std::vector<double> positions_;
  std::vector<double> values_;
};

class Terrain {
 public:
  Terrain() = default;
  Terrain(double base_m, PiecewiseLinear east, PiecewiseLinear north)
      : base_(base_m), east_(std::move(east)), north_(std::move(north)) {}

  // Elevation of the bare terrain (street level) at a map point (m).
  double Elevation(const Eigen::Vector2d& xy) const { return base_ + east_(xy.x()) + north_(xy.y()); }
  // Gradient (dz/dx, dz/dy) at a map point.
  Eigen::Vector2d Gradient(const Eigen::Vector2d& xy) const { return {east_.Slope(xy.x()), north_.Slope(xy.y())}; }
  // Knot positions where the terrain plane changes, for splitting ground geoms.
  const std::vector<double>& x_knots() const { return east_.positions(); }
  const std::vector<double>& y_knots() const { return north_.positions(); }

 private:
  double base_ = 0.0;
  PiecewiseLinear east_;
  PiecewiseLinear north_;
};

}  // namespace sws::worlds
