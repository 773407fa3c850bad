#include "stack/localization/pole_particle_filter.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "stack/common/angle.h"

namespace sws::localization {

PoleParticleFilter::PoleParticleFilter(const LandmarkGrid& map, const PoleParticleFilterConfig& config, RandomStream random)
    : map_(map), config_(config), random_(std::move(random)), motion_(config.motion) {
  q_ = Eigen::Vector3d(config.range_sigma_m * config.range_sigma_m, config.bearing_sigma_rad * config.bearing_sigma_rad,
                       config.signature_sigma_m * config.signature_sigma_m)
           .asDiagonal();
}

void PoleParticleFilter::Initialize(const Rigid2d& pose, const Eigen::Matrix3d& covariance) {
  const Eigen::Matrix3d l = covariance.llt().matrixL();
  particles_.assign(static_cast<size_t>(config_.particles), Particle{});
  for (Particle& p : particles_) {
    const Eigen::Vector3d d = l * Eigen::Vector3d(random_.Normal(), random_.Normal(), random_.Normal());
    p.pose = Rigid2d(pose.translation() + d.head<2>(), pose.rotation() + d(2));
    p.log_weight = -std::log(static_cast<double>(config_.particles));
    p.overrides.reset();
  }
  window_.clear();
  health_ = {};
}

void PoleParticleFilter::Predict(double v_mps, double omega_radps, double dt_s) {
  for (Particle& p : particles_) p.pose = motion_.Sample(p.pose, v_mps, omega_radps, dt_s, random_);
}

PoleParticleFilter::LandmarkState PoleParticleFilter::StateOf(const Particle& p, int index) const {
  if (p.overrides) {
    const auto it = p.overrides->find(index);
    if (it != p.overrides->end()) return it->second;
  }
  const MapLandmark& m = map_[static_cast<size_t>(index)];
  return {m.mean, m.covariance};
}

const LocalizationHealth& PoleParticleFilter::Update(const std::vector<PoleMeasurement>& observations,
                                                     const Rigid2d& base_from_sensor) {
  std::vector<const PoleMeasurement*> usable;
  for (const PoleMeasurement& z : observations)
    if (z(0) <= config_.max_range_m) usable.push_back(&z);
  health_.observations = static_cast<int>(usable.size());
  if (usable.empty() || particles_.empty()) return health_;

  // What an observation the map does not explain is worth: Eq. 20 at the gate for Q alone.
  const double clutter_log_weight = -0.5 * config_.association_gate_chi2 - 0.5 * std::log((2.0 * M_PI * q_).determinant());
  std::vector<int> associated(particles_.size(), 0);
  std::vector<double> nis(particles_.size(), 0.0);
  for (size_t k = 0; k < particles_.size(); ++k) {
    Particle& p = particles_[k];
    const Rigid2d sensor = p.pose * base_from_sensor;
    nearby_.clear();
    map_.Query(sensor.translation(), config_.max_range_m + 1.0, &nearby_);
    std::shared_ptr<Overrides> owned;  // this particle's own copy, made at its first landmark update
    for (const PoleMeasurement* z : usable) {
      int best = -1;
      PoleLikelihood best_like;
      PredictedPole best_prediction;
      for (int j : nearby_) {
        const LandmarkState s = StateOf(p, j);
        const PredictedPole predicted = PredictPole(sensor, s.mean);
        const PoleLikelihood like = PoleWeight(*z, predicted, s.covariance, q_);
        if (like.mahalanobis2 <= config_.association_gate_chi2 && (best < 0 || like.weight > best_like.weight)) {
          best = j;
          best_like = like;
          best_prediction = predicted;
        }
      }
      if (best < 0) {
        p.log_weight += clutter_log_weight;
        continue;
      }
      p.log_weight += std::log(std::max(best_like.weight, 1e-300));
      ++associated[k];
      nis[k] += best_like.mahalanobis2 / 3.0;
      if (!config_.update_landmarks) continue;
      // The particle's EKF update of the landmark it saw (FastSLAM).
      const LandmarkState s = StateOf(p, best);
      const Eigen::Matrix3d gain = s.covariance * best_prediction.h.transpose() * best_like.innovation_covariance.inverse();
      LandmarkState updated;
      updated.mean = s.mean + gain * Innovation(*z, best_prediction.z);
      updated.covariance = (Eigen::Matrix3d::Identity() - gain * best_prediction.h) * s.covariance;
      if (!owned) {
        owned = p.overrides ? std::make_shared<Overrides>(*p.overrides) : std::make_shared<Overrides>();
        p.overrides = owned;
      }
      (*owned)[best] = updated;
    }
  }

  // Normalize; the most likely particle speaks for the association health.
  size_t top = 0;
  for (size_t k = 1; k < particles_.size(); ++k)
    if (particles_[k].log_weight > particles_[top].log_weight) top = k;
  const double top_log = particles_[top].log_weight;
  double sum = 0.0;
  for (Particle& p : particles_) sum += std::exp(p.log_weight - top_log);
  double sum2 = 0.0;
  for (Particle& p : particles_) {
    p.log_weight = p.log_weight - top_log - std::log(sum);
    sum2 += std::exp(2.0 * p.log_weight);
  }
  health_.associated = associated[top];
  health_.effective_particles = 1.0 / sum2;
  window_.push_back({health_.observations, health_.associated, nis[top]});
  while (static_cast<int>(window_.size()) > config_.health_window) window_.pop_front();
  int seen = 0, matched = 0;
  double nis_sum = 0.0;
  for (const WindowEntry& e : window_) seen += e.observations, matched += e.associated, nis_sum += e.nis_sum;
  health_.associated_fraction = seen > 0 ? static_cast<double>(matched) / seen : 0.0;
  health_.mean_nis = matched > 0 ? nis_sum / matched : 0.0;
  health_.lost = seen >= config_.lost_min_observations && health_.associated_fraction < config_.lost_min_associated;

  if (health_.effective_particles < config_.resample_ess_fraction * static_cast<double>(particles_.size())) Resample();
  const Eigen::Matrix3d cov = PoseCovariance();
  health_.spread_m = std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1)));
  return health_;
}

void PoleParticleFilter::Resample() {
  // Systematic (low-variance) resampling: one uniform draw, N equally spaced pointers.
  const size_t n = particles_.size();
  std::vector<Particle> out;
  out.reserve(n);
  const double step = 1.0 / static_cast<double>(n);
  double u = random_.Uniform() * step, cumulative = std::exp(particles_[0].log_weight);
  size_t i = 0;
  for (size_t k = 0; k < n; ++k) {
    const double target = u + static_cast<double>(k) * step;
    while (cumulative < target && i + 1 < n) cumulative += std::exp(particles_[++i].log_weight);
    out.push_back(particles_[i]);
    out.back().log_weight = -std::log(static_cast<double>(n));
  }
  particles_ = std::move(out);
}

Rigid2d PoleParticleFilter::MeanPose() const {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double c = 0.0, s = 0.0;
  for (const Particle& p : particles_) {
    const double w = std::exp(p.log_weight);
    xy += w * p.pose.translation();
    c += w * std::cos(p.pose.rotation());
    s += w * std::sin(p.pose.rotation());
  }
  return Rigid2d(xy, std::atan2(s, c));
}

Eigen::Matrix3d PoleParticleFilter::PoseCovariance() const {
  const Rigid2d mean = MeanPose();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Particle& p : particles_) {
    const double w = std::exp(p.log_weight);
    Eigen::Vector3d d;
    d.head<2>() = p.pose.translation() - mean.translation();
    d(2) = WrapAngle(p.pose.rotation() - mean.rotation());
    cov += w * d * d.transpose();
  }
  return cov;
}

}  // namespace sws::localization
