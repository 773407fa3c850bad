#include "stack/localization/landmark_grid.h"

#include <cmath>

namespace sws::localization {

LandmarkGrid::LandmarkGrid(std::vector<MapLandmark> landmarks, double cell_m)
    : landmarks_(std::move(landmarks)), cell_m_(cell_m) {
  for (size_t i = 0; i < landmarks_.size(); ++i) {
    const Eigen::Vector3d& m = landmarks_[i].mean;
    cells_[Key(static_cast<int64_t>(std::floor(m.x() / cell_m_)), static_cast<int64_t>(std::floor(m.y() / cell_m_)))].push_back(
        static_cast<int>(i));
  }
}

void LandmarkGrid::Query(const Eigen::Vector2d& xy, double radius_m, std::vector<int>* out) const {
  const int64_t x0 = static_cast<int64_t>(std::floor((xy.x() - radius_m) / cell_m_));
  const int64_t x1 = static_cast<int64_t>(std::floor((xy.x() + radius_m) / cell_m_));
  const int64_t y0 = static_cast<int64_t>(std::floor((xy.y() - radius_m) / cell_m_));
  const int64_t y1 = static_cast<int64_t>(std::floor((xy.y() + radius_m) / cell_m_));
  const double r2 = radius_m * radius_m;
  for (int64_t cx = x0; cx <= x1; ++cx) {
    for (int64_t cy = y0; cy <= y1; ++cy) {
      const auto it = cells_.find(Key(cx, cy));
      if (it == cells_.end()) continue;
      for (int i : it->second)
        if ((landmarks_[static_cast<size_t>(i)].mean.head<2>() - xy).squaredNorm() <= r2) out->push_back(i);
    }
  }
}

}  // namespace sws::localization
