#include "worlds/terrain.h"

#include <algorithm>

#include "stack/common/error.h"

namespace sws::worlds {

PiecewiseLinear::PiecewiseLinear(std::vector<double> positions, std::vector<double> values)
    : positions_(std::move(positions)), values_(std::move(values)) {
  SWS_CHECK(positions_.size() == values_.size(), "knot count mismatch");
  for (size_t i = 1; i < positions_.size(); ++i) SWS_CHECK(positions_[i] > positions_[i - 1], "knots must increase");
}

double PiecewiseLinear::operator()(double s) const {
  if (positions_.empty()) return 0.0;
  if (s <= positions_.front()) return values_.front();
  if (s >= positions_.back()) return values_.back();
  const size_t i = std::upper_bound(positions_.begin(), positions_.end(), s) - positions_.begin();
  const double t = (s - positions_[i - 1]) / (positions_[i] - positions_[i - 1]);
  return values_[i - 1] + t * (values_[i] - values_[i - 1]);
}

double PiecewiseLinear::Slope(double s) const {
  if (positions_.size() < 2 || s < positions_.front() || s >= positions_.back()) return 0.0;
  const size_t i = std::upper_bound(positions_.begin(), positions_.end(), s) - positions_.begin();
  return (values_[i] - values_[i - 1]) / (positions_[i] - positions_[i - 1]);
}

}  // namespace sws::worlds
