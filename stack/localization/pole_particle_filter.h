// The chair's localization (paper section 5.4): a Rao-Blackwellized particle filter on a known
// pole map, as FastSLAM 2.0 without map building. Each particle is a pose and its own estimate of
// the landmarks (Eq. 19): the prior map's means and covariances, which enter every association
// (Q_j), optionally refined by the particle's own EKF updates (kept copy-on-write, so a particle
// stores only the landmarks it has updated).
// Prediction samples the velocity motion model; each observation [range, bearing, signature] is
// associated by maximum likelihood (Eq. 20) with the particle's landmarks near it (a spatial
// grid: the cost does not grow with the map), if its weight passes a minimum; the particle's
// weight is multiplied by the associated weight (or by the minimum, for an observation the map
// does not explain). Resampling is systematic, when the effective sample size falls below a
// fraction of the particles. Output: the weighted mean pose and its covariance, and a health
// record that tells a stale or wrong map from a good one.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/localization/landmark_grid.h"
#include "stack/localization/pole_observation.h"
#include "stack/localization/velocity_motion_model.h"

namespace sws::localization {

struct PoleParticleFilterConfig {
  int particles = 60;  // paper
  VelocityMotionModelConfig motion;
  // Measurement noise Q of [range, bearing, signature].
  double range_sigma_m = 0.05;
  double bearing_sigma_rad = 0.02;
  double signature_sigma_m = 0.03;
  double max_range_m = 8.0;  // landmarks farther than this (plus their sigma) from the sensor are not candidates
  // An association needs (z - z_j)' Q_j^-1 (z - z_j) at most this (chi-square, 3 dof, 99 %); an
  // observation without one contributes the Eq. 20 weight at this distance for the best Q_j.
  double association_gate_chi2 = 11.34;
  // The particles' own EKF updates of their landmarks (Eq. 19). Off by default: each particle
  // then pulls the landmarks into its own frame and the map stops correcting it (synthetic
  // sidewalk test: 10-20 cm error with updates, 0.3-3 cm without, from the same start).
  bool update_landmarks = false;
  double resample_ess_fraction = 0.5;
  // Health over the last health_window updates with observations: lost when at least
  // lost_min_observations were made and fewer than lost_min_associated of them were associated.
  int health_window = 20;
  int lost_min_observations = 10;
  double lost_min_associated = 0.3;

  template <class A>
  void Visit(A& a) {
    a("particles", particles, {1, 1'000'000});
    a("motion", motion);
    a("range_sigma_m", range_sigma_m, {1e-4, 10.0});
    a("bearing_sigma_rad", bearing_sigma_rad, {1e-5, 1.0});
    a("signature_sigma_m", signature_sigma_m, {1e-4, 1.0});
    a("max_range_m", max_range_m, {0.1, 1000.0});
    a("association_gate_chi2", association_gate_chi2, {0.01, 1000.0});
    a("update_landmarks", update_landmarks);
    a("resample_ess_fraction", resample_ess_fraction, {0.0, 1.0});
    a("health_window", health_window, {1, 100000});
    a("lost_min_observations", lost_min_observations, {1, 100000});
    a("lost_min_associated", lost_min_associated, {0.0, 1.0});
  }
};

struct LocalizationHealth {
  int observations = 0;            // in this update
  int associated = 0;              // by the most likely particle
  double associated_fraction = 0;  // over the health window
  double mean_nis = 0;             // mean (z - z_j)' Q_j^-1 (z - z_j) / 3 of the associations in the window (about 1 when consistent)
  double spread_m = 0;             // sqrt of the trace of the particles' xy covariance
  double effective_particles = 0;  // 1 / sum w^2 after the update
  bool lost = false;
};

class PoleParticleFilter {
 public:
  PoleParticleFilter(const LandmarkGrid& map, const PoleParticleFilterConfig& config, RandomStream random);

  // Particles drawn around `pose` with the given covariance of (x, y, theta).
  void Initialize(const Rigid2d& pose, const Eigen::Matrix3d& covariance);
  // Odometry (v, omega) over dt_s.
  void Predict(double v_mps, double omega_radps, double dt_s);
  // The observations of one scan, from a sensor at base_from_sensor on the chair.
  const LocalizationHealth& Update(const std::vector<PoleMeasurement>& observations, const Rigid2d& base_from_sensor);

  Rigid2d MeanPose() const;
  Eigen::Matrix3d PoseCovariance() const;
  const LocalizationHealth& health() const { return health_; }
  int particle_count() const { return static_cast<int>(particles_.size()); }

 private:
  struct LandmarkState {
    Eigen::Vector3d mean;
    Eigen::Matrix3d covariance;
  };
  using Overrides = std::map<int, LandmarkState>;  // landmark index -> this particle's estimate
  struct Particle {
    Rigid2d pose;
    double log_weight = 0.0;
    std::shared_ptr<const Overrides> overrides;
  };
  LandmarkState StateOf(const Particle& p, int index) const;
  void Resample();

  const LandmarkGrid& map_;
  PoleParticleFilterConfig config_;
  RandomStream random_;
  VelocityMotionModel motion_;
  Eigen::Matrix3d q_;
  std::vector<Particle> particles_;
  LocalizationHealth health_;
  struct WindowEntry {
    int observations = 0, associated = 0;  // by the most likely particle
    double nis_sum = 0.0;                  // of its associations
  };
  std::deque<WindowEntry> window_;  // the last health_window updates
  std::vector<int> nearby_;                            // scratch
};

}  // namespace sws::localization
