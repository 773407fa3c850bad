#include "stack/localization/reanchoring.h"

#include <algorithm>
#include <cmath>

namespace sws::localization {

Reanchoring::Reanchoring(const LandmarkGrid& map, const ReanchoringConfig& config, const SensorView& view, double query_radius_m)
    : map_(map), config_(config), view_(view), query_radius_m_(query_radius_m) {}

void Reanchoring::Clear() {
  Forget();
  miss_streak_ = 0;
  recent_.clear();
  ambiguity_streak_ = 0;
}

void Reanchoring::Forget() {
  since_fix_.clear();
  since_fix_m_ = 0.0;
}

std::vector<Reanchoring::NearMiss> Reanchoring::NearMisses(const Rigid2d& sensor, const std::vector<const PoleMeasurement*>& unexplained,
                                                           const std::vector<int>& seen, double q_signature,
                                                           const ParticleMap& particle) const {
  std::vector<NearMiss> out;
  std::vector<int> near;
  const double radius = std::min(config_.radius_max_m, config_.radius_m + config_.radius_growth * since_fix_m_);
  for (const PoleMeasurement* z : unexplained) {
    near.clear();
    map_.Query(SightedPoint(sensor, *z), radius, &near);
    for (int j : near) {
      const LandmarkState l = particle.landmark(j);
      const bool same_signature = std::abs((*z)(2) - l.mean(2)) <= 3.0 * std::sqrt(q_signature + l.covariance(2, 2));
      if (same_signature && std::find(seen.begin(), seen.end(), j) == seen.end()) out.push_back({z, j});
    }
  }
  return out;
}

void Reanchoring::Record(int associated, int expected, bool near_misses, bool fixed, const Rigid2d& odometry,
                         const Rigid2d& base_from_sensor, const std::vector<const PoleMeasurement*>& observations) {
  if (associated > 0) miss_streak_ = 0;
  else if (expected > 0 && near_misses) ++miss_streak_;
  ambiguity_streak_ = associated > 0 && near_misses ? ambiguity_streak_ + 1 : 0;
  if (fixed) Forget();
  else Keep(since_fix_, odometry, base_from_sensor, observations);
  if (config_.ambiguity_after_updates > 0) Keep(recent_, odometry, base_from_sensor, observations);
}

void Reanchoring::Keep(std::deque<Scan>& scans, const Rigid2d& odometry, const Rigid2d& base_from_sensor,
                       const std::vector<const PoleMeasurement*>& observations) const {
  if (observations.empty() ||
      (!scans.empty() && (scans.back().odometry.inverse() * odometry).translation().norm() < config_.scan_spacing_m))
    return;
  Scan scan{odometry, base_from_sensor, {}};
  for (const PoleMeasurement* z : observations) scan.observations.push_back(*z);
  scans.push_back(std::move(scan));
  while (static_cast<int>(scans.size()) > config_.memory) scans.pop_front();
}

bool Reanchoring::Due(bool lost, bool map_unseen, int expected_over_window, bool near_misses) const {
  const bool stuck = miss_streak_ >= config_.after_updates || lost;
  return stuck && map_unseen && expected_over_window >= config_.min_expected && since_fix_m_ >= config_.min_travel_m &&
         near_misses && config_.fraction > 0.0;
}

Reanchoring::Explanation Reanchoring::Explain(const std::deque<Scan>& scans, const Rigid2d& now, const Rigid2d& odometry,
                                              const ParticleMap& particle) const {
  std::vector<int> explained, expected, nearby;
  Explanation out;
  for (const Scan& scan : scans) {
    const Rigid2d pose = now * (odometry.inverse() * scan.odometry);
    const Rigid2d sensor = pose * scan.base_from_sensor;
    nearby.clear();
    map_.Query(sensor.translation(), query_radius_m_, &nearby);
    for (int j : nearby)
      if (view_.Sees(sensor, particle.landmark(j).mean)) expected.push_back(j);
    for (const PoleMeasurement& z : scan.observations) {
      double log_weight = 0.0;
      const int j = particle.associate(sensor, z, nearby, &log_weight);
      if (j >= 0) explained.push_back(j);
      out.log_weight += log_weight;
    }
  }
  for (std::vector<int>* ids : {&explained, &expected}) {
    std::sort(ids->begin(), ids->end());
    ids->erase(std::unique(ids->begin(), ids->end()), ids->end());
  }
  out.explained = static_cast<int>(explained.size());
  out.expected = static_cast<int>(expected.size());
  return out;
}

std::pair<Rigid2d, Reanchoring::Explanation> Reanchoring::Best(const std::deque<Scan>& scans, const std::vector<NearMiss>& near_misses,
                                                               const Rigid2d& estimate, const Rigid2d& base_from_sensor,
                                                               const Rigid2d& odometry, const ParticleMap& particle) const {
  // The hypotheses: for each near miss and heading, the pose from which the sensor sees the
  // landmark at exactly the observed range and bearing. The best explains the most distinct
  // landmarks over the scans, then has the highest weight.
  const auto pose_seeing = [&](const PoleMeasurement& z, int j, double heading) {
    const double sensor_heading = heading + base_from_sensor.rotation();
    const Eigen::Vector2d sensor_xy =
        particle.landmark(j).mean.head<2>() - z(0) * Eigen::Vector2d(std::cos(sensor_heading + z(1)), std::sin(sensor_heading + z(1)));
    return Rigid2d(sensor_xy - Eigen::Rotation2Dd(heading) * base_from_sensor.translation(), heading);
  };
  const int steps = static_cast<int>(std::floor(config_.heading_span_rad / config_.heading_step_rad + 1e-9));
  Rigid2d chosen;
  Explanation best{-1, 0, 0.0};
  for (const NearMiss& miss : near_misses) {
    for (int s = -steps; s <= steps; ++s) {
      const Rigid2d pose = pose_seeing(*miss.observation, miss.landmark, estimate.rotation() + s * config_.heading_step_rad);
      const Explanation e = Explain(scans, pose, odometry, particle);
      if (e.explained > best.explained || (e.explained == best.explained && e.log_weight > best.log_weight)) chosen = pose, best = e;
    }
  }
  return {chosen, best};
}

std::optional<Rigid2d> Reanchoring::Hypothesis(const std::vector<NearMiss>& near_misses, const Rigid2d& estimate,
                                               const Rigid2d& base_from_sensor, const Rigid2d& odometry, const ParticleMap& particle) {
  const auto [chosen, best] = Best(since_fix_, near_misses, estimate, base_from_sensor, odometry, particle);
  const double reach = config_.reach_m + config_.reach_per_m * since_fix_m_;
  if ((chosen.translation() - estimate.translation()).norm() > reach || best.explained < config_.min_landmarks ||
      best.explained <= Explain(since_fix_, estimate, odometry, particle).explained || best.explained < config_.min_seen * best.expected)
    return std::nullopt;
  miss_streak_ = 0;
  Forget();
  return chosen;
}

bool Reanchoring::AmbiguityDue(bool lost, bool near_misses) const {
  return config_.ambiguity_after_updates > 0 && !lost && near_misses && ambiguity_streak_ >= config_.ambiguity_after_updates &&
         config_.fraction > 0.0;
}

std::optional<Rigid2d> Reanchoring::Alternative(const std::vector<NearMiss>& near_misses, const Rigid2d& estimate,
                                                const Rigid2d& base_from_sensor, const Rigid2d& odometry, const ParticleMap& particle) {
  const Explanation present = Explain(recent_, estimate, odometry, particle);
  const auto [chosen, best] = Best(recent_, near_misses, estimate, base_from_sensor, odometry, particle);
  if ((chosen.translation() - estimate.translation()).norm() > config_.radius_m || best.explained < config_.min_landmarks ||
      best.explained <= present.explained || best.log_weight <= present.log_weight || best.explained < config_.min_seen * best.expected)
    return std::nullopt;
  ambiguity_streak_ = 0;
  return chosen;
}

}  // namespace sws::localization
