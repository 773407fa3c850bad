// A spatial index over the landmark map, so the particle filter's association looks only at the
// landmarks near a pose and its update cost does not grow with the size of a city map: a hash
// grid of square cells.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace sws::localization {

// A prior-map landmark: mean [x, y, s] (map frame, s its radius) and the covariance of that mean.
struct MapLandmark {
  int id = 0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 1e-4;
};

class LandmarkGrid {
 public:
  explicit LandmarkGrid(std::vector<MapLandmark> landmarks, double cell_m = 8.0);
  size_t size() const { return landmarks_.size(); }
  const MapLandmark& operator[](size_t i) const { return landmarks_[i]; }
  // Appends to `out` the indices of the landmarks within radius_m of xy.
  void Query(const Eigen::Vector2d& xy, double radius_m, std::vector<int>* out) const;

 private:
  int64_t Key(int64_t cx, int64_t cy) const { return (cx << 32) ^ (cy & 0xffffffff); }
  std::vector<MapLandmark> landmarks_;
  double cell_m_;
  std::unordered_map<int64_t, std::vector<int>> cells_;
};

}  // namespace sws::localization
