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
// Health looks both ways: the share of observations the map explains (low with clutter, a
// thinned map, or when lost) and the share of the map's landmarks in view that were seen (low
// with occlusion, or when lost). Lost needs both low: clutter alone or occlusion alone is not.
// Re-anchoring (sensor resetting, reanchoring.h) redraws part of the set around a pose that
// explains the scans since the last fix, when the set has lost the map.
// Two additions keep the heading where mapped poles are few (docs/localization.md): the motion
// noise's mean is taken out at each prediction, so the estimate follows the odometry while it
// coasts, and the set is aligned on the pose that the sightings of the last tens of metres give
// when fitted through the odometry as one rigid body (sighting_window.h).
#pragma once

#include <map>
#include <memory>
#include <unordered_map>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/random.h"
#include "stack/common/rigid_transform.h"
#include "stack/localization/health_window.h"
#include "stack/localization/landmark_grid.h"
#include "stack/localization/pole_observation.h"
#include "stack/localization/reanchoring.h"
#include "stack/localization/sighting_window.h"
#include "stack/localization/velocity_motion_model.h"

namespace sws::localization {

struct PoleParticleFilterConfig {
  int particles = 60;  // paper
  // The start: from Initialize the set holds start_particles (when more than `particles`; 0: off)
  // until its heading spread is below start_heading_sigma_rad, it is lost, or start_max_m have
  // been driven; the next resampling then draws `particles`. While a single mapped pole is in
  // view the heading is not observable (a rotation about the pole explains its sightings), the
  // weights along that rotation are noise, and each update moves the mean of a small set along
  // it by about its spread over sqrt(effective particles): 60 particles from a start 50 mrad
  // uncertain end tens of mrad off the heading the start gave, and a coast after it leaves the
  // track. ChairFilterDefaults sets it.
  int start_particles = 0;
  double start_heading_sigma_rad = 0.01;
  double start_max_m = 30.0;
  // The paper's a2, a tenth of its a1 and a3 (noise from translation) and 3 % of its a4: at the
  // chair's 50 Hz odometry the paper's a3 spreads the heading by 4.5 mrad per root second, so the
  // filter's heading follows the last few sightings and leaves a stretch without mapped poles
  // 10-20 mrad off, and its a1 spreads the set so far along the track on such a stretch that it
  // comes out on the pole beside the mapped one (docs/localization.md; tuning worlds 1-10 at half
  // the landmarks: 12 failures in 30 runs with the paper's, 5 with these, the sighting window, the
  // mean-preserving noise and the kernel below). Its a4 spreads a 90 degree turn over 5 s by
  // 31 mrad (sqrt(a4 / steps) of the turn), where the gyrodometry errs by 0.2-0.7 %: the set comes
  // out of each corner so wide in heading that one pole's sightings place it anywhere in that fan
  // (tuning world 4: 10 mrad off after a corner, 1 m across the track 100 m on); 0.003 spreads it
  // by 0.35 % (tuning worlds at half the landmarks: 6 failures -> 3).
  VelocityMotionModelConfig motion{0.005, 0.01, 0.0001, 0.003};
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
  // Each update's log-likelihood (Eq. 20 over its observations) is multiplied by this before it
  // enters the weights; 1 counts every update in full. Successive sweeps see the same poles, with
  // the same segmentation and map errors, from a pose a fifth of a metre on: counted as
  // independent, they make the set commit within a sweep or two to the first explanation of a
  // pole, and where an unmapped pole hides a mapped one 0.6 m behind it that explanation is one
  // pole along, and no particle is left where the truth is when the sightings that tell the two
  // apart arrive. 0.2 counts about the sweeps of a metre's travel as one look (tuning worlds 1-10
  // at half the landmarks, new subsets: 24 of 30 runs without a failure at 1, 27 at 0.2 and 0.3,
  // the other 3 on world 4's map, which is 0.5 m off along its south street; 1D medians 0.008,
  // 0.010, 0.009 m). ChairFilterDefaults sets it.
  double likelihood_exponent = 1.0;

  // Where the particles' poses are drawn from. "motion": the motion model alone at each
  // prediction (FastSLAM 1.0's proposal; the paper's, with its exaggerated a1..a4). "observations":
  // FastSLAM 2.0's (Montemerlo et al. 2003): between corrections each particle moves noise-free
  // while the filter carries the motion noise as a covariance in the frame of the last correction;
  // at a correction each particle's pose is updated by its associated sightings as an EKF, drawn
  // from that Gaussian, and weighted by the sightings' likelihood under its prior. With a motion
  // model fitted to the odometry's true noise (a range-bearing robot's), the motion proposal puts
  // few particles where the sightings say and the set shrinks below the posterior; this one does not.
  // It has no slip ratios (Predict's `slipping` is not used): it is for range-bearing robots.
  std::string proposal = "motion";
  // The motion proposal: the set's weighted mean of the sampled noise is taken out of every
  // particle at each prediction, so that the estimate follows the odometry between corrections
  // instead of random-walking by the noise / sqrt(effective particles) (with the paper's noise
  // and 60 particles, 12.8 mrad worst heading error over a 14 s coast in the unit test, 3.3 mrad
  // without the random walk); the spread is the model's.
  bool mean_preserving_noise = true;
  double resample_ess_fraction = 0.5;
  // Regularized resampling with kernel shrinkage (Liu and West 2001): after a resampling each
  // pose moves to a x + (1 - a) mean + N(0, h^2 Sigma), Sigma the set's weighted covariance
  // before it, a = sqrt(1 - h^2), so the set keeps its mean and spread but not its duplicates.
  // h = resample_kernel_h; 0 is plain resampling. Where the motion noise is small beside the
  // posterior (a range-bearing robot's fitted odometry, the chair's a3), duplicates barely part
  // and the set shrinks to a few poses (docs/range-bearing.md); with the chair's a3 and plain
  // resampling a start 77 mrad off was never corrected (tuning world 2).
  double resample_kernel_h = 0.3;
  // Health over the last health_window updates with observations: lost when at least
  // lost_min_observations were made and fewer than lost_min_associated of them were associated,
  // and of the distinct map landmarks expected in view over the window (within expected_range_m
  // and the field of view; at least lost_min_expected of them) fewer than lost_min_seen were
  // seen at least once. Two: the lidar misses a single pole in view for 4 s often enough (with
  // half the landmarks, at 1 the flag was up 10.7 % of the time on an accurate pose, at 2 2.6 %).
  // Where the map has nothing in view the chair coasts on odometry; that is not lost.
  int health_window = 20;
  int lost_min_observations = 10;
  double lost_min_associated = 0.3;
  int lost_min_expected = 2;
  double lost_min_seen = 0.3;
  double expected_min_range_m = 0.0;
  double expected_range_m = 8.0;
  double field_of_view_rad = 4.71;  // the nodding Hokuyo's 270 degrees
  ReanchoringConfig recovery;  // re-anchoring (reanchoring.h): keys recovery_*
  // Alignment on the sighting window (sighting_window.h): the most likely particle's sightings
  // over the last align_window_m, fitted as one rigid body through the odometry, give the pose
  // with a heading good to a few mrad where the filter's own, held only by the last few
  // sightings, may be tens of mrad off: entering a stretch without mapped poles, or after one,
  // where a single pole's sightings trade a lateral error for a heading error. When the fit holds
  // at least align_min_sightings of align_min_landmarks distinct landmarks at least
  // align_min_spread_m apart, fits them within align_max_rms_m, its heading is good to
  // align_max_heading_sigma_rad, its older and newer halves alone agree on the heading within
  // align_max_split_rad (the odometry did not turn off within the window: at 10 mrad the ACFR
  // Car Park's Ute, whose odometry is poorer than the chair's, went from 0.066-0.069 m RMSE to
  // 0.074-0.079 m; at 5 mrad it is 0.068-0.069 m, and the chair's 30 tuning runs are the same to
  // the last digit as at 10), and the filter's mean
  // heading is more than align_min_sigmas of the newer half's sigma off the newer half's, the
  // whole set moves rigidly onto the pose the newer half gives (its fit has less of the
  // odometry's drift since the window's middle), if that is within align_max_shift_m: farther is
  // a wrong association or a slip, not drift. align_window_m 0 turns it off.
  double align_window_m = 60.0;
  int align_min_sightings = 8;
  int align_min_landmarks = 3;
  double align_min_spread_m = 8.0;
  double align_max_rms_m = 0.15;
  double align_max_heading_sigma_rad = 0.003;
  double align_max_split_rad = 0.005;
  double align_min_sigmas = 3.0;
  double align_max_shift_m = 0.5;

  template <class A>
  void Visit(A& a) {
    a("particles", particles, {1, 1'000'000});
    a("start_particles", start_particles, {0, 1'000'000});
    a("start_heading_sigma_rad", start_heading_sigma_rad, {0.0, 3.2});
    a("start_max_m", start_max_m, {0.0, 1e6});
    a("motion", motion);
    a("range_sigma_m", range_sigma_m, {1e-4, 10.0});
    a("bearing_sigma_rad", bearing_sigma_rad, {1e-5, 1.0});
    a("signature_sigma_m", signature_sigma_m, {1e-4, 1.0});
    a("max_range_m", max_range_m, {0.1, 1000.0});
    a("association_gate_chi2", association_gate_chi2, {0.01, 1000.0});
    a("update_landmarks", update_landmarks);
    a("likelihood_exponent", likelihood_exponent, {0.001, 1.0});

    a("proposal", proposal, OneOf{{"motion", "observations"}});
    a("mean_preserving_noise", mean_preserving_noise);
    a("resample_ess_fraction", resample_ess_fraction, {0.0, 1.0});
    a("resample_kernel_h", resample_kernel_h, {0.0, 1.0});
    a("health_window", health_window, {1, 100000});
    a("lost_min_observations", lost_min_observations, {1, 100000});
    a("lost_min_associated", lost_min_associated, {0.0, 1.0});
    a("lost_min_expected", lost_min_expected, {1, 100000});
    a("lost_min_seen", lost_min_seen, {0.0, 1.0});
    a("expected_min_range_m", expected_min_range_m, {0.0, 1000.0});
    a("expected_range_m", expected_range_m, {0.1, 1000.0});
    a("field_of_view_rad", field_of_view_rad, {0.01, 6.3});
    recovery.Visit(a);
    a("align_window_m", align_window_m, {0.0, 10000.0});
    a("align_min_sightings", align_min_sightings, {1, 100000});
    a("align_min_landmarks", align_min_landmarks, {2, 100000});
    a("align_min_spread_m", align_min_spread_m, {0.0, 10000.0});
    a("align_max_rms_m", align_max_rms_m, {0.0, 100.0});
    a("align_max_heading_sigma_rad", align_max_heading_sigma_rad, {0.0, 3.2});
    a("align_max_split_rad", align_max_split_rad, {0.0, 3.2});
    a("align_min_sigmas", align_min_sigmas, {0.0, 1000.0});
    a("align_max_shift_m", align_max_shift_m, {0.0, 1000.0});
  }
};

// The chair's (scenarios' LocalizeConfig): the defaults with a start set of 600 and a
// likelihood exponent of 0.2 (tuning worlds 1-10 at half the landmarks: docs/localization.md).
PoleParticleFilterConfig ChairFilterDefaults();

struct LocalizationHealth {
  int observations = 0;            // in this update
  int associated = 0;              // by the most likely particle
  int expected = 0;                // map landmarks in view of the most likely particle
  double associated_fraction = 0;  // of the observations, over the health window
  double seen_fraction = 0;        // of the distinct landmarks expected over the health window, those seen
  int recoveries = 0;              // re-anchorings so far
  int alignments = 0;              // moves onto the sighting window's pose so far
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
  // Odometry (v, omega) over dt_s, and whether a wheel slipped (OdometryStep::slipping).
  void Predict(double v_mps, double omega_radps, double dt_s, bool slipping = false);
  // The observations of one scan, from a sensor at base_from_sensor on the chair. landmark_ids,
  // when given (one per observation), are the ids the sensor read (a barcode, a tag; -1: none):
  // an observation with an id is that map landmark's, without a gate (known correspondence), and
  // one whose id is not in the map (another robot, an unmapped tag) is no landmark and is
  // ignored; an observation without one is associated by maximum likelihood (Eq. 20).
  const LocalizationHealth& Update(const std::vector<PoleMeasurement>& observations, const Rigid2d& base_from_sensor,
                                   const std::vector<int>& landmark_ids = {});

  Rigid2d MeanPose() const;
  Eigen::Matrix3d PoseCovariance() const;
  const LocalizationHealth& health() const { return health_; }
  int particle_count() const { return static_cast<int>(particles_.size()); }

 private:
  using Overrides = std::map<int, LandmarkState>;  // landmark index -> this particle's estimate
  struct Particle {
    Rigid2d pose;
    double log_weight = 0.0;
    double slip_ratio = 0.0;      // this particle's share of the encoder distance lost to the current slip
    double heading_at_correction = 0.0;  // the observations proposal: its heading at the last correction
    std::shared_ptr<const Overrides> overrides;
  };
  // The observations proposal: the particle's pose drawn from its prior (the noise-free pose and
  // the carried motion covariance) updated by the associated sightings; returns the log of their
  // likelihood under the prior.
  double DrawFromObservations(Particle& p, const Rigid2d& base_from_sensor, const std::vector<const PoleMeasurement*>& z,
                              const std::vector<int>& landmarks);
  // The carried motion covariance in the map frame for a particle of this heading at the last correction.
  Eigen::Matrix3d MotionCovariance(double heading_at_correction) const;
  LandmarkState StateOf(const Particle& p, int index) const;
  // An EKF update of a landmark by observation z (FastSLAM).
  static LandmarkState Refined(const LandmarkState& s, const PoleMeasurement& z, const PredictedPole& prediction,
                               const PoleLikelihood& like);
  // The most likely landmark among `candidates` for observation z from `particle`'s sensor pose,
  // if one passes the gate (-1: none), with its likelihood and prediction.
  int Associate(const Particle& particle, const Rigid2d& sensor, const PoleMeasurement& z, const std::vector<int>& candidates,
                PoleLikelihood* like, PredictedPole* prediction) const;
  // Associate for the observations proposal: the carried motion covariance widens each candidate's gate.
  int AssociateWithMotion(const Particle& particle, const Rigid2d& base_from_sensor, const PoleMeasurement& z,
                          const std::vector<int>& candidates, PoleLikelihood* like, PredictedPole* prediction) const;
  // Systematic resampling to `count` particles.
  void Resample(size_t count);
  // The most likely particle's map, for re-anchoring.
  ParticleMap MapOf(const Particle& p) const;
  std::vector<size_t> OrderByWeight() const;  // particle indices, least likely first
  // Re-anchoring took `pose`: the least likely particles (`order`: OrderByWeight) are redrawn around it.
  void Redraw(const Rigid2d& pose, const std::vector<size_t>& order);
  // Moves the set onto the sighting window's pose if its fit passes and the mean is off it (align_* above); true if it did.
  bool Align();

  const LandmarkGrid& map_;
  std::unordered_map<int, int> index_of_id_;  // map landmark id -> index in map_
  PoleParticleFilterConfig config_;
  bool observations_proposal_ = false;  // config_.proposal == "observations"
  RandomStream random_;
  VelocityMotionModel motion_;
  Eigen::Matrix3d q_;
  double clutter_log_weight_;  // what an observation the map does not explain is worth: Eq. 20 at the gate for Q alone
  std::vector<Particle> particles_;
  LocalizationHealth health_;
  HealthWindow window_;  // the last health_window updates
  bool slipping_ = false;  // the last prediction was during a wheel slip
  Rigid2d odometry_;     // the odometry (v, omega) integrated since Initialize, noise-free
  double travelled_m_ = 0.0;  // its distance
  bool starting_ = false;     // the set still holds start_particles
  SightingWindow fixes_;      // the most likely particle's sightings while not lost, in odometry_'s frame
  // The observations proposal: the motion since the last correction (noise-free) and the
  // covariance of its noise, both in the frame of the pose at that correction.
  Rigid2d since_correction_;
  Eigen::Matrix3d motion_covariance_ = Eigen::Matrix3d::Zero();
  SensorView view_;  // where landmarks are expected in view (expected_*, field_of_view_rad)
  Reanchoring reanchoring_;
  std::vector<int> nearby_;                            // scratch
};

}  // namespace sws::localization
