#include "stack/localization/sighting_window.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sws::localization {

void SightingWindow::Add(double travelled_m, const Eigen::Vector2d& point_in_odom, const Eigen::Vector2d& landmark,
                         int landmark_index, double landmark_variance_m2, double weight) {
  sightings_.push_back({travelled_m, point_in_odom, landmark, landmark_index, landmark_variance_m2, weight});
  while (!sightings_.empty() && sightings_.front().travelled_m < travelled_m - length_m_) sightings_.pop_front();
}

std::optional<SightingFit> SightingWindow::Fit(double from_m, double to_m) const {
  // Weighted centroids, then the rotation that best turns the centred points onto the centred
  // landmarks: theta = atan2(sum w (a x b), sum w (a . b)).
  double w_sum = 0.0;
  Eigen::Vector2d a_mean = Eigen::Vector2d::Zero(), b_mean = Eigen::Vector2d::Zero();
  std::vector<int> indices;
  std::vector<Eigen::Vector2d> distinct;
  std::vector<double> distinct_variance;
  for (const Sighting& s : sightings_) {
    if (s.travelled_m < from_m || s.travelled_m > to_m) continue;
    w_sum += s.weight;
    a_mean += s.weight * s.point;
    b_mean += s.weight * s.landmark;
    if (std::find(indices.begin(), indices.end(), s.landmark_index) == indices.end())
      indices.push_back(s.landmark_index), distinct.push_back(s.landmark), distinct_variance.push_back(s.landmark_variance_m2);
  }
  if (distinct.size() < 2 || w_sum <= 0.0) return std::nullopt;
  a_mean /= w_sum;
  b_mean /= w_sum;
  double dot = 0.0, cross = 0.0, moment = 0.0;
  int count = 0;
  for (const Sighting& s : sightings_) {
    if (s.travelled_m < from_m || s.travelled_m > to_m) continue;
    const Eigen::Vector2d a = s.point - a_mean, b = s.landmark - b_mean;
    dot += s.weight * a.dot(b);
    cross += s.weight * (a.x() * b.y() - a.y() * b.x());
    moment += s.weight * a.squaredNorm();
    ++count;
  }
  SightingFit fit;
  const double theta = std::atan2(cross, dot);
  fit.map_from_odom = Rigid2d(b_mean - Eigen::Rotation2Dd(theta) * a_mean, theta);
  double squared = 0.0;
  for (const Sighting& s : sightings_)
    if (s.travelled_m >= from_m && s.travelled_m <= to_m) squared += s.weight * (fit.map_from_odom * s.point - s.landmark).squaredNorm();
  fit.rms_m = std::sqrt(squared / w_sum);
  fit.sightings = count;
  double l_sum = 0.0;
  Eigen::Vector2d l_mean = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < distinct.size(); ++i) l_sum += 1.0 / distinct_variance[i], l_mean += distinct[i] / distinct_variance[i];
  l_mean /= l_sum;
  double l_moment = 0.0;
  for (size_t i = 0; i < distinct.size(); ++i) l_moment += (distinct[i] - l_mean).squaredNorm() / distinct_variance[i];
  fit.heading_sigma_rad = moment > 0.0 && l_moment > 0.0 ? std::sqrt(1.0 / moment + 1.0 / l_moment) : 1e9;
  fit.landmarks = static_cast<int>(distinct.size());
  for (size_t i = 0; i < distinct.size(); ++i)
    for (size_t j = i + 1; j < distinct.size(); ++j) fit.spread_m = std::max(fit.spread_m, (distinct[i] - distinct[j]).norm());
  return fit;
}

}  // namespace sws::localization
