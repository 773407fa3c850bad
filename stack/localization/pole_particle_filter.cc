#include "stack/localization/pole_particle_filter.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "stack/common/angle.h"
#include "stack/common/error.h"

namespace sws::localization {

PoleParticleFilterConfig ChairFilterDefaults() {
  PoleParticleFilterConfig c;
  c.start_particles = 600;
  c.likelihood_exponent = 0.2;
  return c;
}

PoleParticleFilter::PoleParticleFilter(const LandmarkGrid& map, const PoleParticleFilterConfig& config, RandomStream random)
    : map_(map),
      config_(config),
      random_(std::move(random)),
      motion_(config.motion),
      window_(config.health_window),
      fixes_(config.align_window_m),
      view_{config.expected_min_range_m, config.expected_range_m, config.field_of_view_rad},
      reanchoring_(map, config.recovery, view_, config.max_range_m + 1.0) {
  observations_proposal_ = config.proposal == "observations";
  SWS_CHECK(!(observations_proposal_ && config.update_landmarks), "the observations proposal does not update landmarks");
  q_ = Eigen::Vector3d(config.range_sigma_m * config.range_sigma_m, config.bearing_sigma_rad * config.bearing_sigma_rad,
                       config.signature_sigma_m * config.signature_sigma_m)
           .asDiagonal();
  for (size_t i = 0; i < map_.size(); ++i) index_of_id_.emplace(map_[i].id, static_cast<int>(i));
  clutter_log_weight_ = -0.5 * config.association_gate_chi2 - 0.5 * std::log((2.0 * M_PI * q_).determinant());
}

void PoleParticleFilter::Initialize(const Rigid2d& pose, const Eigen::Matrix3d& covariance) {
  const Eigen::Matrix3d l = covariance.llt().matrixL();
  starting_ = config_.start_particles > config_.particles;
  const int count = starting_ ? config_.start_particles : config_.particles;
  particles_.assign(static_cast<size_t>(count), Particle{});
  for (Particle& p : particles_) {
    const Eigen::Vector3d d = l * Eigen::Vector3d(random_.Normal(), random_.Normal(), random_.Normal());
    p.pose = Rigid2d(pose.translation() + d.head<2>(), pose.rotation() + d(2));
    p.log_weight = -std::log(static_cast<double>(count));
    p.heading_at_correction = p.pose.rotation();
    p.overrides.reset();
  }
  since_correction_ = Rigid2d();
  motion_covariance_.setZero();
  window_.Clear();
  health_ = {};
  odometry_ = Rigid2d();
  travelled_m_ = 0.0;
  fixes_.Clear();
  reanchoring_.Clear();
}

void PoleParticleFilter::Predict(double v_mps, double omega_radps, double dt_s, bool slipping) {
  if (slipping && !slipping_) {
    // Each particle's slip ratio, less the set's weighted mean of them: until the sightings
    // tell, the set's mean drives the encoders' distance.
    double mean_ratio = 0.0;
    for (Particle& p : particles_) {
      p.slip_ratio = random_.Uniform(-1.0, 1.0) * config_.motion.max_slip_ratio;
      mean_ratio += std::exp(p.log_weight) * p.slip_ratio;
    }
    if (config_.mean_preserving_noise)
      for (Particle& p : particles_) p.slip_ratio -= mean_ratio;
  }
  slipping_ = slipping;
  odometry_ = DriveArc(odometry_, v_mps, omega_radps, dt_s);
  reanchoring_.Travel(std::abs(v_mps * dt_s));
  travelled_m_ += std::abs(v_mps * dt_s);
  if (observations_proposal_) {
    // The noise is carried, not sampled: it is drawn at the next correction, with the sightings.
    motion_covariance_ = motion_.Propagate(since_correction_, v_mps, omega_radps, dt_s, motion_covariance_);
    since_correction_ = DriveArc(since_correction_, v_mps, omega_radps, dt_s);
    for (Particle& p : particles_) p.pose = DriveArc(p.pose, v_mps, omega_radps, dt_s);
    return;
  }
  if (!config_.mean_preserving_noise) {
    for (Particle& p : particles_)
      p.pose = motion_.Sample(p.pose, v_mps * (slipping ? 1.0 - p.slip_ratio : 1.0), omega_radps, dt_s, random_);
    return;
  }
  // Each particle's noise, less the set's weighted mean of it: the spread grows as the model
  // says, the mean moves with the odometry. The noise is taken against the particle's own
  // (slipped) arc, so what the sightings taught the set about a slip stays in its mean.
  Eigen::Vector3d mean_noise = Eigen::Vector3d::Zero();
  for (Particle& p : particles_) {
    const double v = v_mps * (slipping ? 1.0 - p.slip_ratio : 1.0);
    const Rigid2d free = DriveArc(p.pose, v, omega_radps, dt_s);
    p.pose = motion_.Sample(p.pose, v, omega_radps, dt_s, random_);
    mean_noise += std::exp(p.log_weight) *
                  Eigen::Vector3d(p.pose.translation().x() - free.translation().x(), p.pose.translation().y() - free.translation().y(),
                                  WrapAngle(p.pose.rotation() - free.rotation()));
  }
  for (Particle& p : particles_) p.pose = Rigid2d(p.pose.translation() - mean_noise.head<2>(), p.pose.rotation() - mean_noise(2));
}

int PoleParticleFilter::Associate(const Particle& p, const Rigid2d& sensor, const PoleMeasurement& z,
                                  const std::vector<int>& candidates, PoleLikelihood* best_like,
                                  PredictedPole* best_prediction) const {
  int best = -1;
  for (int j : candidates) {
    const LandmarkState s = StateOf(p, j);
    const PredictedPole predicted = PredictPole(sensor, s.mean);
    const PoleLikelihood like = PoleWeight(z, predicted, s.covariance, q_);
    if (like.mahalanobis2 <= config_.association_gate_chi2 && (best < 0 || like.weight > best_like->weight)) {
      best = j;
      *best_like = like;
      *best_prediction = predicted;
    }
  }
  return best;
}

int PoleParticleFilter::AssociateWithMotion(const Particle& particle, const Rigid2d& base_from_sensor, const PoleMeasurement& z,
                                            const std::vector<int>& candidates, PoleLikelihood* best_like,
                                            PredictedPole* best_prediction) const {
  // As Associate, with the carried motion covariance in each innovation covariance: after a
  // stretch without a fix the particles have not spread, the covariance has.
  const Eigen::Matrix3d cov = MotionCovariance(particle.heading_at_correction);
  const Rigid2d sensor = particle.pose * base_from_sensor;
  int best = -1;
  for (int j : candidates) {
    const LandmarkState s = StateOf(particle, j);
    const PredictedPole predicted = PredictPole(sensor, s.mean);
    const Eigen::Matrix3d hx = PoleJacobianInPose(particle.pose, base_from_sensor, s.mean);
    const PoleLikelihood like = PoleWeight(z, predicted, s.covariance, q_ + hx * cov * hx.transpose());
    if (like.mahalanobis2 <= config_.association_gate_chi2 && (best < 0 || like.weight > best_like->weight)) {
      best = j;
      *best_like = like;
      *best_prediction = predicted;
    }
  }
  return best;
}

LandmarkState PoleParticleFilter::Refined(const LandmarkState& s, const PoleMeasurement& z,
                                                              const PredictedPole& prediction, const PoleLikelihood& like) {
  const Eigen::Matrix3d gain = s.covariance * prediction.h.transpose() * like.innovation_covariance.inverse();
  return {s.mean + gain * Innovation(z, prediction.z), (Eigen::Matrix3d::Identity() - gain * prediction.h) * s.covariance};
}

LandmarkState PoleParticleFilter::StateOf(const Particle& p, int index) const {
  if (p.overrides) {
    const auto it = p.overrides->find(index);
    if (it != p.overrides->end()) return it->second;
  }
  const MapLandmark& m = map_[static_cast<size_t>(index)];
  return {m.mean, m.covariance};
}

const LocalizationHealth& PoleParticleFilter::Update(const std::vector<PoleMeasurement>& observations,
                                                     const Rigid2d& base_from_sensor, const std::vector<int>& landmark_ids) {
  SWS_CHECK(landmark_ids.empty() || landmark_ids.size() == observations.size(), "one landmark id per observation");
  std::vector<const PoleMeasurement*> usable;
  std::vector<int> known;  // per usable observation, the map index its id names (-1: no id)
  for (size_t i = 0; i < observations.size(); ++i) {
    const PoleMeasurement& z = observations[i];
    if (z(0) > config_.max_range_m) continue;
    int index = -1;
    if (!landmark_ids.empty() && landmark_ids[i] >= 0) {
      const auto it = index_of_id_.find(landmark_ids[i]);
      if (it == index_of_id_.end()) continue;  // not a landmark of the map
      index = it->second;
    }
    usable.push_back(&z);
    known.push_back(index);
  }
  health_.observations = static_cast<int>(usable.size());
  if (particles_.empty()) return health_;
  // An update without observations leaves the weights alone but still enters the health window,
  // so that old evidence ages out while the chair passes a stretch with no pole.

  std::vector<int> associated(particles_.size(), 0);
  std::vector<double> nis(particles_.size(), 0.0);
  // Per particle, the landmark each usable observation went to (-1: none), for the health below.
  std::vector<std::vector<int>> associations(particles_.size(), std::vector<int>(usable.size(), -1));
  for (size_t k = 0; k < particles_.size() && !usable.empty(); ++k) {
    Particle& p = particles_[k];
    const double prior_log_weight = p.log_weight;
    const Rigid2d sensor = p.pose * base_from_sensor;
    nearby_.clear();
    map_.Query(sensor.translation(), config_.max_range_m + 1.0, &nearby_);
    std::shared_ptr<Overrides> owned;  // this particle's own copy, made at its first landmark update
    std::vector<const PoleMeasurement*> drawn_z;  // the observations proposal's associated sightings ...
    std::vector<int> drawn_landmarks;             // ... and their landmarks
    for (size_t i = 0; i < usable.size(); ++i) {
      const PoleMeasurement* z = usable[i];
      PoleLikelihood best_like;
      PredictedPole best_prediction;
      int best = known[i];
      if (best >= 0) {
        const LandmarkState s = StateOf(p, best);
        best_prediction = PredictPole(sensor, s.mean);
        best_like = PoleWeight(*z, best_prediction, s.covariance, q_);
      } else {
        best = observations_proposal_ ? AssociateWithMotion(p, base_from_sensor, *z, nearby_, &best_like, &best_prediction)
                                      : Associate(p, sensor, *z, nearby_, &best_like, &best_prediction);
      }
      associations[k][i] = best;
      if (best < 0) {
        p.log_weight += clutter_log_weight_;
        continue;
      }
      if (observations_proposal_) {  // weighted below, with the pose it draws
        ++associated[k];
        nis[k] += best_like.mahalanobis2 / 3.0;
        drawn_z.push_back(z);
        drawn_landmarks.push_back(best);
        continue;
      }
      // Eq. 20; in logs for a known landmark, which may be far from a particle's prediction and
      // must still rank it.
      p.log_weight += known[i] >= 0 ? -0.5 * best_like.mahalanobis2 -
                                          0.5 * std::log((2.0 * M_PI * best_like.innovation_covariance).determinant())
                                    : std::log(std::max(best_like.weight, 1e-300));
      ++associated[k];
      nis[k] += best_like.mahalanobis2 / 3.0;
      if (!config_.update_landmarks) continue;
      // The particle's EKF update of the landmark it saw (FastSLAM).
      const LandmarkState updated = Refined(StateOf(p, best), *z, best_prediction, best_like);
      if (!owned) {
        owned = p.overrides ? std::make_shared<Overrides>(*p.overrides) : std::make_shared<Overrides>();
        p.overrides = owned;
      }
      (*owned)[best] = updated;
    }
    if (observations_proposal_) p.log_weight += DrawFromObservations(p, base_from_sensor, drawn_z, drawn_landmarks);
    p.log_weight = prior_log_weight + config_.likelihood_exponent * (p.log_weight - prior_log_weight);
  }
  if (observations_proposal_ && !usable.empty()) {  // a correction: the carried noise is in the poses now
    since_correction_ = Rigid2d();
    motion_covariance_.setZero();
    for (Particle& p : particles_) p.heading_at_correction = p.pose.rotation();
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

  // What the most likely particle sees: the landmarks it associated, those it expected in view,
  // and the near misses.
  const Particle& best = particles_[top];
  const Rigid2d sensor = best.pose * base_from_sensor;
  nearby_.clear();
  map_.Query(sensor.translation(), config_.max_range_m + 1.0, &nearby_);
  std::vector<int> seen_landmarks;
  std::vector<const PoleMeasurement*> unexplained;
  for (size_t i = 0; i < usable.size(); ++i) {
    if (associations[top][i] >= 0) seen_landmarks.push_back(associations[top][i]);
    else unexplained.push_back(usable[i]);
  }
  HealthWindow::Entry entry{health_.observations, health_.associated, {}, seen_landmarks, nis[top]};
  for (int j : nearby_)
    if (view_.Sees(sensor, StateOf(best, j).mean)) entry.expected.push_back(j);
  const int expected = static_cast<int>(entry.expected.size());
  health_.expected = expected;
  const ParticleMap best_map = MapOf(best);
  const std::vector<Reanchoring::NearMiss> near_misses = reanchoring_.NearMisses(sensor, unexplained, seen_landmarks, q_(2, 2), best_map);

  window_.Add(std::move(entry));
  const HealthWindow::Summary summary = window_.Summarize();
  const int expected_sum = summary.expected;
  health_.associated_fraction = summary.associated_fraction;
  health_.seen_fraction = summary.seen_fraction;
  health_.mean_nis = summary.mean_nis;
  const bool map_unseen = summary.map_unseen(config_.lost_min_seen);
  health_.lost = summary.lost(config_.lost_min_observations, config_.lost_min_associated, config_.lost_min_expected, config_.lost_min_seen);

  // The sighting window: the fixes while not lost, and the set aligned on it.
  if (config_.align_window_m > 0.0) {
    if (health_.associated > 0 && !health_.lost) {
      for (size_t i = 0; i < usable.size(); ++i) {
        const int j = associations[top][i];
        if (j < 0) continue;
        const PoleMeasurement& z = *usable[i];
        const LandmarkState l = StateOf(best, j);
        fixes_.Add(travelled_m_, odometry_ * SightedPoint(base_from_sensor, z), l.mean.head<2>(), j, 0.5 * l.covariance.topLeftCorner<2, 2>().trace(),
                   1.0 / (q_(0, 0) + z(0) * z(0) * q_(1, 1)));
      }
    }
    if (!health_.lost) health_.alignments += Align();
  }

  reanchoring_.Record(health_.associated, expected, !near_misses.empty(), health_.associated > 0 && !health_.lost, odometry_,
                      base_from_sensor, usable);
  // Re-anchoring when the set has lost the map (Hypothesis), or while associating when another
  // pose explains the recent scans better (Alternative).
  const bool due = reanchoring_.Due(health_.lost, map_unseen, expected_sum, !near_misses.empty());
  if (due || reanchoring_.AmbiguityDue(health_.lost, !near_misses.empty())) {
    // Among particles equally likely (every one unexplained), the last in weight order speaks.
    const std::vector<size_t> order = OrderByWeight();
    const Particle& likeliest = particles_[order.back()];
    const auto test = due ? &Reanchoring::Hypothesis : &Reanchoring::Alternative;
    if (const std::optional<Rigid2d> pose =
            (reanchoring_.*test)(near_misses, likeliest.pose, base_from_sensor, odometry_, MapOf(likeliest))) {
      Redraw(*pose, order);
      ++health_.recoveries;
    }
  }
  // The start set gives way to `particles` at its first resampling after the heading is known.
  if (starting_ && (health_.lost || travelled_m_ >= config_.start_max_m ||
                    std::sqrt(std::max(0.0, PoseCovariance()(2, 2))) < config_.start_heading_sigma_rad)) {
    starting_ = false;
    Resample(static_cast<size_t>(config_.particles));
  } else if (!usable.empty() &&
             health_.effective_particles < config_.resample_ess_fraction * static_cast<double>(particles_.size())) {
    Resample(particles_.size());
  }
  const Eigen::Matrix3d cov = PoseCovariance();
  health_.spread_m = std::sqrt(std::max(0.0, cov(0, 0) + cov(1, 1)));
  return health_;
}

Eigen::Matrix3d PoleParticleFilter::MotionCovariance(double heading_at_correction) const {
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  j.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(heading_at_correction).toRotationMatrix();
  return j * motion_covariance_ * j.transpose();
}

double PoleParticleFilter::DrawFromObservations(Particle& p, const Rigid2d& base_from_sensor,
                                                const std::vector<const PoleMeasurement*>& z, const std::vector<int>& landmarks) {
  Eigen::Vector3d mean(p.pose.translation().x(), p.pose.translation().y(), p.pose.rotation());
  Eigen::Matrix3d cov = MotionCovariance(p.heading_at_correction);
  double log_likelihood = 0.0;
  for (size_t i = 0; i < z.size(); ++i) {
    const LandmarkState s = StateOf(p, landmarks[i]);
    const Rigid2d pose(mean.head<2>(), mean(2));
    const PredictedPole predicted = PredictPole(pose * base_from_sensor, s.mean);
    const Eigen::Matrix3d hx = PoleJacobianInPose(pose, base_from_sensor, s.mean);
    const Eigen::Matrix3d innovation_cov = hx * cov * hx.transpose() + predicted.h * s.covariance * predicted.h.transpose() + q_;
    const Eigen::Matrix3d inverse = innovation_cov.inverse();
    const Eigen::Vector3d nu = Innovation(*z[i], predicted.z);
    log_likelihood += -0.5 * nu.dot(inverse * nu) - 0.5 * std::log((2.0 * M_PI * innovation_cov).determinant());
    const Eigen::Matrix3d gain = cov * hx.transpose() * inverse;
    mean += gain * nu;
    cov = (Eigen::Matrix3d::Identity() - gain * hx) * cov;
    cov = 0.5 * (cov + cov.transpose()).eval();
  }
  const Eigen::Matrix3d l = (cov + 1e-12 * Eigen::Matrix3d::Identity()).llt().matrixL();
  const Eigen::Vector3d x = mean + l * Eigen::Vector3d(random_.Normal(), random_.Normal(), random_.Normal());
  p.pose = Rigid2d(x.head<2>(), WrapAngle(x(2)));
  return log_likelihood;
}

bool PoleParticleFilter::Align() {
  const std::optional<SightingFit> fit = fixes_.Fit(travelled_m_);
  if (!fit || fit->sightings < config_.align_min_sightings || fit->landmarks < config_.align_min_landmarks ||
      fit->spread_m < config_.align_min_spread_m || fit->rms_m > config_.align_max_rms_m ||
      fit->heading_sigma_rad > config_.align_max_heading_sigma_rad)
    return false;
  // The odometry must not have turned off within the window: the older and the newer half,
  // fitted alone, agree on the heading within align_max_split_rad (the chair's drifts a few
  // mrad in 60 m; a rigid fit through more would pull the estimate by it).
  const double middle = 0.5 * (std::max(fixes_.first_m(), travelled_m_ - config_.align_window_m) + fixes_.last_m());
  const std::optional<SightingFit> older = fixes_.Fit(travelled_m_ - config_.align_window_m, middle);
  const std::optional<SightingFit> newer = fixes_.Fit(middle, travelled_m_);
  if (!older || !newer ||
      std::abs(WrapAngle(older->map_from_odom.rotation() - newer->map_from_odom.rotation())) > config_.align_max_split_rad)
    return false;
  // The pose now from the newer half: the odometry's drift since the whole window's middle is
  // not in it.
  const Rigid2d target = newer->map_from_odom * odometry_;
  const Rigid2d mean = MeanPose();
  if (std::abs(WrapAngle(target.rotation() - mean.rotation())) <= config_.align_min_sigmas * newer->heading_sigma_rad ||
      (target.translation() - mean.translation()).norm() > config_.align_max_shift_m)
    return false;
  // Rigidly: the set keeps its spread about the new mean.
  const Rigid2d delta = target * mean.inverse();
  for (Particle& p : particles_) {
    p.pose = delta * p.pose;
    p.heading_at_correction = WrapAngle(p.heading_at_correction + delta.rotation());
  }
  return true;
}

ParticleMap PoleParticleFilter::MapOf(const Particle& p) const {
  ParticleMap out;
  out.landmark = [this, &p](int j) { return StateOf(p, j); };
  out.associate = [this, &p](const Rigid2d& sensor, const PoleMeasurement& z, const std::vector<int>& candidates, double* log_weight) {
    PoleLikelihood like;
    PredictedPole prediction;
    const int j = Associate(p, sensor, z, candidates, &like, &prediction);
    *log_weight = j >= 0 ? std::log(std::max(like.weight, 1e-300)) : clutter_log_weight_;
    return j;
  };
  return out;
}

std::vector<size_t> PoleParticleFilter::OrderByWeight() const {
  std::vector<size_t> order(particles_.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return particles_[a].log_weight < particles_[b].log_weight; });
  return order;
}

void PoleParticleFilter::Redraw(const Rigid2d& pose, const std::vector<size_t>& order) {
  // The least likely particles go; the new ones scatter around the pose by the sensor's noise
  // at the range of the near misses.
  const Particle best = particles_[order.back()];
  const size_t count = static_cast<size_t>(std::lround(config_.recovery.fraction * static_cast<double>(particles_.size())));
  for (size_t i = 0; i < count && i + 1 < order.size(); ++i) {
    Particle& p = particles_[order[i]];
    p = best;
    p.pose = Rigid2d(pose.translation() + config_.range_sigma_m * Eigen::Vector2d(random_.Normal(), random_.Normal()),
                     pose.rotation() + config_.bearing_sigma_rad * random_.Normal());
  }
  // Every particle equally likely: the next observations decide.
  for (Particle& p : particles_) p.log_weight = -std::log(static_cast<double>(particles_.size()));
}

void PoleParticleFilter::Resample(size_t count) {
  // Systematic (low-variance) resampling: one uniform draw, `count` equally spaced pointers.
  const size_t n = particles_.size();
  const double h = config_.resample_kernel_h;
  const Rigid2d mean = h > 0.0 ? MeanPose() : Rigid2d();
  const Eigen::Matrix3d kernel_l = h > 0.0 ? (h * h * PoseCovariance() + 1e-12 * Eigen::Matrix3d::Identity()).llt().matrixL().toDenseMatrix()
                                           : Eigen::Matrix3d::Zero();
  std::vector<Particle> out;
  out.reserve(count);
  const double step = 1.0 / static_cast<double>(count);
  double u = random_.Uniform() * step, cumulative = std::exp(particles_[0].log_weight);
  size_t i = 0;
  for (size_t k = 0; k < count; ++k) {
    const double target = u + static_cast<double>(k) * step;
    while (cumulative < target && i + 1 < n) cumulative += std::exp(particles_[++i].log_weight);
    out.push_back(particles_[i]);
    out.back().log_weight = -std::log(static_cast<double>(count));
  }
  if (h > 0.0) {
    const double a = std::sqrt(1.0 - h * h);
    for (Particle& p : out) {
      const Eigen::Vector3d jitter = kernel_l * Eigen::Vector3d(random_.Normal(), random_.Normal(), random_.Normal());
      const Eigen::Vector2d xy = a * p.pose.translation() + (1.0 - a) * mean.translation() + jitter.head<2>();
      const double heading = mean.rotation() + a * WrapAngle(p.pose.rotation() - mean.rotation()) + jitter(2);
      p.pose = Rigid2d(xy, WrapAngle(heading));
    }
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
  if (observations_proposal_ && !particles_.empty()) cov += MotionCovariance(particles_.front().heading_at_correction);
  return cov;
}

}  // namespace sws::localization
