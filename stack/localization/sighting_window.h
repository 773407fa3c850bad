// The particle filter's recent fixes, for holding its heading where mapped poles are few. Each
// sighting the most likely particle associated is kept as the point it was seen at in the
// odometry's frame (the noise-free odometric pose then, times the sighting in the base frame)
// beside the map landmark's position. Over a few tens of metres the chair's odometry turns a few
// mrad off, while the filter's heading, which its motion noise lets follow the last few sightings
// only, was 10-58 mrad off as it left the last mapped pole behind; over 60 m 20 mrad is a metre
// across the track (docs/localization.md). The least-squares rigid fit of all the points onto
// their landmarks at once (weighted 2D Procrustes, Umeyama 1991 without scale) gives
// map_from_odom, and so the pose now, from every sighting over the window.
#pragma once

#include <Eigen/Core>
#include <deque>
#include <optional>

#include "stack/common/rigid_transform.h"

namespace sws::localization {

struct SightingFit {
  Rigid2d map_from_odom;
  double rms_m = 0.0;        // weighted RMS distance of the fitted points from their landmarks
  int sightings = 0;
  int landmarks = 0;         // distinct landmarks among them
  double spread_m = 0.0;     // the largest distance between two of those landmarks
  // The fit's heading uncertainty: the sightings' noise, 1 / sqrt(sum w |a - a_mean|^2), and the
  // landmarks' (each sighting of one landmark shares its error), the same over the distinct
  // landmarks with 1 / their variance.
  double heading_sigma_rad = 0.0;
};

class SightingWindow {
 public:
  // Sightings made over the last length_m of odometry distance are kept.
  explicit SightingWindow(double length_m) : length_m_(length_m) {}

  // A sighting at odometry distance travelled_m: the point in the odometry frame, the map
  // landmark's position, index and variance (m^2, per axis), and the weight (1 / the point's
  // variance, m^-2).
  void Add(double travelled_m, const Eigen::Vector2d& point_in_odom, const Eigen::Vector2d& landmark, int landmark_index,
           double landmark_variance_m2, double weight);
  void Clear() { sightings_.clear(); }
  int size() const { return static_cast<int>(sightings_.size()); }

  // The fit over the sightings within length_m of now_m; none with fewer than two distinct landmarks.
  std::optional<SightingFit> Fit(double now_m) const { return Fit(now_m - length_m_, now_m); }
  // The fit over the sightings made between from_m and to_m of odometry distance.
  std::optional<SightingFit> Fit(double from_m, double to_m) const;
  // The odometry distances of the oldest and the newest sighting kept.
  double first_m() const { return sightings_.empty() ? 0.0 : sightings_.front().travelled_m; }
  double last_m() const { return sightings_.empty() ? 0.0 : sightings_.back().travelled_m; }

 private:
  struct Sighting {
    double travelled_m;
    Eigen::Vector2d point, landmark;
    int landmark_index;
    double landmark_variance_m2;
    double weight;
  };
  double length_m_;
  std::deque<Sighting> sightings_;
};

}  // namespace sws::localization
