#include "stack/mapping/ekf_slam.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "stack/common/angle.h"
#include "stack/common/error.h"

namespace sws::mapping {

namespace {

Eigen::Matrix2d Rotation(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// A correspondence that passed the gate: observation `observation` to M_v2 landmark `target`
// (target >= 0) or to M_v1 landmark -1 - target.
struct Pair {
  double cost;
  int observation;
  int target;
  bool operator<(const Pair& o) const {
    return std::tie(cost, observation, target) < std::tie(o.cost, o.observation, o.target);
  }
};

}  // namespace

EkfSlam::EkfSlam(const Rigid2d& map_from_base, const Eigen::Matrix3d& initial_covariance, const EkfSlamConfig& config)
    : config_(config), mu_(Eigen::VectorXd::Zero(3)), p_(Eigen::MatrixXd::Zero(3, 3)) {
  Reserve(3 + 3 * 64);
  mu_.head<3>() << map_from_base.translation(), map_from_base.rotation();
  p_.topLeftCorner<3, 3>() = initial_covariance.triangularView<Eigen::Lower>();
}

void EkfSlam::Reserve(int dim) {
  if (dim <= mu_.size()) return;
  const int capacity = std::max<int>(dim, 2 * static_cast<int>(mu_.size()));
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(capacity);
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(capacity, capacity);
  mu.head(dim_) = mu_.head(dim_);
  p.topLeftCorner(dim_, dim_) = p_.topLeftCorner(dim_, dim_);
  mu_.swap(mu);
  p_.swap(p);
}

void EkfSlam::FullColumn(int c, Eigen::Ref<Eigen::VectorXd> out) const {
  out.segment(c, dim_ - c) = p_.col(c).segment(c, dim_ - c);
  out.head(c) = p_.row(c).head(c).transpose();
}

Eigen::Matrix3d EkfSlam::LandmarkBlock(int i) const {
  const int r = 3 + 3 * i;
  return p_.block<3, 3>(r, r).selfadjointView<Eigen::Lower>();
}

Eigen::Matrix3d EkfSlam::PoseLandmarkBlock(int i) const { return p_.block<3, 3>(3 + 3 * i, 0).transpose(); }

EkfSlam::Noise EkfSlam::NoiseOf(const Observation& z) const {
  const double sr = z.sigma_range_m > 0 ? z.sigma_range_m : config_.sigma_range_m;
  const double sb = z.sigma_bearing_rad > 0 ? z.sigma_bearing_rad : config_.sigma_bearing_rad;
  const double ss = z.sigma_signature_m > 0 ? z.sigma_signature_m : config_.sigma_signature_m;
  return {sr * sr, sb * sb, ss * ss};
}

void EkfSlam::SetPriorMap(const LandmarkMap& prior, const std::vector<Anchor>& anchors) {
  std::vector<PriorLandmark> out;
  std::set<int> ids;
  for (const Landmark& l : prior) {
    if (!ids.insert(l.id).second) throw InputError("prior map: landmark id " + std::to_string(l.id) + " appears twice");
    if (!l.position_m.allFinite() || !l.covariance_m2.allFinite()) {
      throw InputError("prior map: landmark " + std::to_string(l.id) + " has a non-finite position or covariance");
    }
    out.push_back({l, -1, false});
    next_id_ = std::max(next_id_, l.id + 1);
  }
  for (int a = 0; a < static_cast<int>(anchors.size()); ++a) {
    const Anchor& anchor = anchors[a];
    const std::string name = "anchor '" + anchor.name + "'";
    int best = -1;
    if (anchor.landmark_id >= 0) {
      for (int i = 0; i < static_cast<int>(out.size()); ++i) {
        if (out[i].landmark.id == anchor.landmark_id) best = i;
      }
      if (best < 0) {
        throw InputError(name + ": no landmark with id " + std::to_string(anchor.landmark_id) + " in the prior map");
      }
    } else {
      double best_d = config_.anchor_match_radius_m;
      for (int i = 0; i < static_cast<int>(out.size()); ++i) {
        const double d = (out[i].landmark.position_m - anchor.position_m).norm();
        if (d <= best_d) {
          best_d = d;
          best = i;
        }
      }
      if (best < 0) {
        throw InputError(name + ": no prior landmark within " + std::to_string(config_.anchor_match_radius_m) +
                         " m of (" + std::to_string(anchor.position_m.x()) + ", " +
                         std::to_string(anchor.position_m.y()) + ")");
      }
    }
    if (!(anchor.sigma_m > 0) || !anchor.position_m.allFinite()) {
      throw InputError(name + ": needs a finite position and sigma_m > 0");
    }
    if (out[best].anchor >= 0) {
      throw InputError(name + ": landmark " + std::to_string(out[best].landmark.id) + " is already tagged by anchor '" +
                       anchors[out[best].anchor].name + "'");
    }
    out[best].anchor = a;
  }
  prior_ = std::move(out);
  anchors_ = anchors;
}

void EkfSlam::Predict(const Rigid2d& previous_from_current, const Eigen::Matrix3d& q) {
  const double th = mu_(2);
  const Eigen::Vector2d u = previous_from_current.translation();
  const Eigen::Matrix2d r = Rotation(th);
  Eigen::Matrix3d f = Eigen::Matrix3d::Identity();  // d(x (+) u)/dx
  f.block<2, 1>(0, 2) = Eigen::Vector2d(-std::sin(th) * u.x() - std::cos(th) * u.y(),
                                        std::cos(th) * u.x() - std::sin(th) * u.y());
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();  // d(x (+) u)/du
  g.topLeftCorner<2, 2>() = r;
  mu_.head<2>() += r * u;
  mu_(2) = WrapAngle(th + previous_from_current.rotation());
  const Eigen::Matrix3d pxx = p_.topLeftCorner<3, 3>().selfadjointView<Eigen::Lower>();
  const Eigen::Matrix3d pxx_new = f * pxx * f.transpose() + g * q * g.transpose();
  p_.topLeftCorner<3, 3>() = pxx_new.triangularView<Eigen::Lower>();
  const int n = dim_ - 3;
  if (n > 0) p_.block(3, 0, n, 3) = p_.block(3, 0, n, 3) * f.transpose();  // P_mx F^T
  travel_m_ += u.norm();
}

Eigen::Vector2d EkfSlam::Measure(const Eigen::Vector3d& pose, const Eigen::Vector2d& landmark,
                                 const Rigid2d& base_from_sensor, Eigen::Matrix<double, 2, 3>* h_pose,
                                 Eigen::Matrix2d* h_landmark) {
  const Eigen::Matrix2d r_mb_t = Rotation(pose(2)).transpose();
  const Eigen::Matrix2d r_bs_t = base_from_sensor.RotationMatrix().transpose();
  const Eigen::Vector2d q = r_mb_t * (landmark - pose.head<2>());  // in the base frame
  const Eigen::Vector2d p = r_bs_t * (q - base_from_sensor.translation());  // in the sensor frame
  const double range2 = p.squaredNorm(), range = std::sqrt(range2);
  const Eigen::Vector2d z(range, std::atan2(p.y(), p.x()));
  if (h_pose || h_landmark) {
    Eigen::Matrix2d dz_dp;
    dz_dp << p.x() / range, p.y() / range, -p.y() / range2, p.x() / range2;
    const Eigen::Matrix2d dp_dm = r_bs_t * r_mb_t;
    if (h_landmark) *h_landmark = dz_dp * dp_dm;
    if (h_pose) {
      h_pose->leftCols<2>() = -dz_dp * dp_dm;
      h_pose->col(2) = dz_dp * (r_bs_t * Eigen::Vector2d(q.y(), -q.x()));
    }
  }
  return z;
}

void EkfSlam::AddAt(const Eigen::Vector2d& position, const Eigen::Matrix2d& covariance, double signature,
                    double signature_variance) {
  Reserve(dim_ + 3);
  const int r = dim_;
  mu_.segment<3>(r) << position, signature;
  p_.block(r, 0, 3, r).setZero();
  p_.block<3, 3>(r, r).setZero();
  p_.block<2, 2>(r, r) = covariance.triangularView<Eigen::Lower>();
  p_(r + 2, r + 2) = signature_variance;
  dim_ += 3;
}

void EkfSlam::AddFromObservation(const Observation& z, const Noise& noise, const Rigid2d& base_from_sensor) {
  Reserve(dim_ + 3);
  const Rigid2d map_from_base(mu_.head<2>(), mu_(2));
  const Rigid2d map_from_sensor = map_from_base * base_from_sensor;
  const double c = std::cos(z.bearing_rad), s = std::sin(z.bearing_rad);
  const Eigen::Vector2d m = map_from_sensor * Eigen::Vector2d(z.range_m * c, z.range_m * s);
  Eigen::Matrix<double, 2, 3> gx;  // dm/d(x, y, theta)
  gx.leftCols<2>().setIdentity();
  gx.col(2) << -(m.y() - mu_(1)), m.x() - mu_(0);
  Eigen::Matrix2d polar;
  polar << c, -z.range_m * s, s, z.range_m * c;
  const Eigen::Matrix2d gz = map_from_sensor.RotationMatrix() * polar;  // dm/d(range, bearing)
  const int r = dim_;
  // Cross-covariance with everything: Gx * P_{x, all} (Eq. 13 extended to the whole state).
  Eigen::Matrix<double, Eigen::Dynamic, 3> px(dim_, 3);
  for (int k = 0; k < 3; ++k) FullColumn(k, px.col(k));
  p_.block(r, 0, 2, r) = gx * px.transpose();
  p_.block(r + 2, 0, 1, r).setZero();
  const Eigen::Matrix3d pxx = px.topRows<3>();
  const Eigen::Matrix2d pmm =
      gx * pxx * gx.transpose() + gz * Eigen::Vector2d(noise.range2, noise.bearing2).asDiagonal() * gz.transpose();  // Eq. 13
  p_.block<3, 3>(r, r).setZero();
  p_.block<2, 2>(r, r) = pmm.triangularView<Eigen::Lower>();
  p_(r + 2, r + 2) = noise.signature2;
  mu_.segment<3>(r) << m, z.signature_m;
  dim_ += 3;
}

EkfSlamUpdateStats EkfSlam::Update(const std::vector<Observation>& observations, const Rigid2d& base_from_sensor) {
  EkfSlamUpdateStats stats;
  ++updates_;
  Association a = Associate(observations, base_from_sensor);
  // The outcomes (1)-(3) of each observation, then (2) as one batched update, then (3) for the
  // moved v1 landmarks without an anchor, then the candidates of the prior-free ones.
  std::vector<std::pair<int, int>> batch;  // (observation, M_v2 landmark index)
  std::vector<int> moved_from_observation;  // observations that initialise their M_v1 landmark
  std::vector<int> unmatched;
  SortOutcomes(a, &batch, &moved_from_observation, &unmatched, &stats);
  if (!batch.empty()) BatchUpdate(observations, a.noise, batch, base_from_sensor);
  InitialiseMovedLandmarks(observations, a, moved_from_observation, base_from_sensor);
  UpdateCandidates(observations, a.noise, unmatched, base_from_sensor, &stats);
  return stats;
}

EkfSlam::Association EkfSlam::Associate(const std::vector<Observation>& observations, const Rigid2d& base_from_sensor) const {
  const int m = static_cast<int>(observations.size());
  const int n = LandmarkCount();
  const Eigen::Vector3d pose = mu_.head<3>();
  const Rigid2d map_from_sensor = Rigid2d(pose.head<2>(), pose(2)) * base_from_sensor;
  const Eigen::Matrix3d pxx = p_.topLeftCorner<3, 3>().selfadjointView<Eigen::Lower>();
  const double sigma_position = std::sqrt(pxx(0, 0) + pxx(1, 1));
  const double sigma_heading = std::sqrt(pxx(2, 2));
  const double gate_max = std::max(config_.association_gate, config_.new_landmark_gate);

  Association result;
  std::vector<Noise>& noise = result.noise;
  std::vector<bool>& usable = result.usable;
  std::vector<double>& min_d2 = result.min_d2;
  noise.resize(static_cast<size_t>(m));
  usable.assign(static_cast<size_t>(m), false);
  min_d2.assign(static_cast<size_t>(m), std::numeric_limits<double>::infinity());
  std::vector<Eigen::Vector2d> projected(m);
  std::vector<double> search_base(m);
  for (int i = 0; i < m; ++i) {
    const Observation& z = observations[i];
    SWS_CHECK(std::isfinite(z.range_m) && std::isfinite(z.bearing_rad) && std::isfinite(z.signature_m),
              "EkfSlam::Update: non-finite observation");
    noise[i] = NoiseOf(z);
    usable[i] = z.range_m > 0 && z.range_m <= config_.max_range_m;
    projected[i] = map_from_sensor * Eigen::Vector2d(z.range_m * std::cos(z.bearing_rad), z.range_m * std::sin(z.bearing_rad));
    // Every d^2 <= gate lies within sqrt(gate * trace S) of the projection; trace S is bounded by
    // the square of the summed standard deviations (pose, heading, range, bearing, landmark).
    search_base[i] = sigma_position + z.range_m * (sigma_heading + std::sqrt(noise[i].bearing2)) + std::sqrt(noise[i].range2);
  }

  // MLC: every gated pair's cost is its negative log-likelihood, d^2 + ln det S.
  std::vector<Pair> pairs;
  const auto consider = [&](int i, int target, const Eigen::Vector3d& landmark, const Eigen::Matrix3d& pmm,
                            const Eigen::Matrix3d& pxm) {
    const Observation& z = observations[i];
    Eigen::Matrix<double, 2, 3> hx2;
    Eigen::Matrix2d hm2;
    const Eigen::Vector2d zhat = Measure(pose, landmark.head<2>(), base_from_sensor, &hx2, &hm2);
    Eigen::Matrix3d hx = Eigen::Matrix3d::Zero(), hm = Eigen::Matrix3d::Zero();
    hx.topRows<2>() = hx2;
    hm.topLeftCorner<2, 2>() = hm2;
    hm(2, 2) = 1.0;
    const Eigen::Matrix3d cross = hx * pxm * hm.transpose();
    Eigen::Matrix3d s = hx * pxx * hx.transpose() + hm * pmm * hm.transpose() + cross + cross.transpose();
    s.diagonal() += Eigen::Vector3d(noise[i].range2, noise[i].bearing2, noise[i].signature2);
    const Eigen::Vector3d nu(z.range_m - zhat(0), AngleDifference(z.bearing_rad, zhat(1)), z.signature_m - landmark(2));
    const Eigen::LLT<Eigen::Matrix3d> llt(s);
    const double d2 = nu.dot(llt.solve(nu));
    min_d2[i] = std::min(min_d2[i], d2);
    if (d2 <= config_.association_gate) {
      const Eigen::Matrix3d l = llt.matrixL();
      const double log_det = 2.0 * (std::log(l(0, 0)) + std::log(l(1, 1)) + std::log(l(2, 2)));
      pairs.push_back({d2 + log_det, i, target});
    }
  };
  for (int j = 0; j < n; ++j) {
    const int r = 3 + 3 * j;
    const Eigen::Vector3d landmark = mu_.segment<3>(r);
    const double sigma_landmark = std::sqrt(p_(r, r) + p_(r + 1, r + 1));
    Eigen::Matrix3d pmm, pxm;
    bool loaded = false;
    for (int i = 0; i < m; ++i) {
      if (!usable[i]) continue;
      const double radius = std::sqrt(gate_max) * (search_base[i] + sigma_landmark) + 1e-9;
      if ((landmark.head<2>() - projected[i]).squaredNorm() > radius * radius) continue;
      if (!loaded) {
        pmm = LandmarkBlock(j);
        pxm = PoseLandmarkBlock(j);
        loaded = true;
      }
      consider(i, j, landmark, pmm, pxm);
    }
  }
  for (int j = 0; j < static_cast<int>(prior_.size()); ++j) {
    if (prior_[j].moved) continue;
    const Landmark& l = prior_[j].landmark;
    // The prior seen in the filter's frame (SetPriorFrame).
    const Eigen::Vector2d position = state_from_prior_ * l.position_m;
    const Eigen::Matrix2d rotation = state_from_prior_.RotationMatrix();
    const Eigen::Vector3d landmark(position.x(), position.y(), l.signature_m);
    Eigen::Matrix3d pmm = Eigen::Matrix3d::Zero();
    pmm.topLeftCorner<2, 2>() = rotation * l.covariance_m2 * rotation.transpose();
    pmm(2, 2) = l.signature_sigma_m * l.signature_sigma_m;
    const double sigma_landmark = std::sqrt(l.covariance_m2.trace());
    for (int i = 0; i < m; ++i) {
      if (!usable[i]) continue;
      const double radius = std::sqrt(gate_max) * (search_base[i] + sigma_landmark) + 1e-9;
      if ((position - projected[i]).squaredNorm() > radius * radius) continue;
      consider(i, -1 - j, landmark, pmm, Eigen::Matrix3d::Zero());
    }
  }

  // Mutual exclusion: the cheapest pairs first; an observation or landmark is taken once.
  std::sort(pairs.begin(), pairs.end());
  std::vector<int>& assigned = result.assigned;
  std::vector<bool>& has_assignment = result.has_assignment;
  assigned.assign(static_cast<size_t>(m), 0);
  has_assignment.assign(static_cast<size_t>(m), false);
  std::set<int> taken;
  for (const Pair& pair : pairs) {
    if (has_assignment[pair.observation] || taken.count(pair.target)) continue;
    has_assignment[pair.observation] = true;
    assigned[pair.observation] = pair.target;
    taken.insert(pair.target);
  }

  return result;
}

void EkfSlam::SortOutcomes(const Association& a, std::vector<std::pair<int, int>>* batch, std::vector<int>* moved_from_observation,
                           std::vector<int>* unmatched, EkfSlamUpdateStats* stats) {
  const int m = static_cast<int>(a.assigned.size());
  // (3) with an anchor: the landmark enters at the anchor's position and the observation then
  // updates the filter like any other (the known correspondence that closes loops).
  for (int i = 0; i < m; ++i) {
    if (!a.has_assignment[i]) {
      if (a.usable[i] && config_.add_unmatched && a.min_d2[i] > config_.new_landmark_gate) {
        unmatched->push_back(i);
      } else {
        ++stats->discarded;  // (1)
      }
      continue;
    }
    const int target = a.assigned[i];
    if (target >= 0) {
      batch->push_back({i, target});  // (2)
      ++stats->updated;
      continue;
    }
    PriorLandmark& prior = prior_[-1 - target];
    prior.moved = true;
    ++stats->moved_from_prior;
    if (prior.anchor >= 0) {
      const Anchor& anchor = anchors_[prior.anchor];
      const double ss = prior.landmark.signature_sigma_m;
      AddAt(anchor.position_m, Eigen::Matrix2d::Identity() * anchor.sigma_m * anchor.sigma_m, prior.landmark.signature_m,
            ss * ss);
      landmarks_.push_back({prior.landmark.id, 0, {prior.landmark.id, anchor.name}});
      batch->push_back({i, LandmarkCount() - 1});
      ++stats->anchored;
    } else if (config_.moved_keeps_prior) {
      // The v1 landmark enters with its own mean and covariance (Eq. 13), in the filter's frame,
      // and the observation updates it: v1's GPS-registered positions keep the filter anchored
      // between the satellite-tagged landmarks.
      const Eigen::Matrix2d rotation = state_from_prior_.RotationMatrix();
      const double ss = prior.landmark.signature_sigma_m;
      AddAt(state_from_prior_ * prior.landmark.position_m, rotation * prior.landmark.covariance_m2 * rotation.transpose(),
            prior.landmark.signature_m, ss * ss);
      landmarks_.push_back({prior.landmark.id, 0, {prior.landmark.id, ""}});
      batch->push_back({i, LandmarkCount() - 1});
    } else {
      moved_from_observation->push_back(i);
    }
  }

}

void EkfSlam::BatchUpdate(const std::vector<Observation>& observations, const std::vector<Noise>& noise,
                          const std::vector<std::pair<int, int>>& batch, const Rigid2d& base_from_sensor) {
  const Eigen::Vector3d pose = mu_.head<3>();
  // (2): one batched EKF update over every associated observation.
  const int k = 3 * static_cast<int>(batch.size());
  const int t = 3 + k;  // touched state columns: the pose and each landmark's (x, y, s)
  std::vector<int> columns = {0, 1, 2};
  for (const auto& [i, j] : batch) {
    for (int c = 0; c < 3; ++c) columns.push_back(3 + 3 * j + c);
  }
  Eigen::MatrixXd c_full(dim_, t);
  for (int c = 0; c < t; ++c) FullColumn(columns[c], c_full.col(c));
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(k, t);
  Eigen::VectorXd nu(k);
  Eigen::VectorXd r_diag(k);
  for (int b = 0; b < static_cast<int>(batch.size()); ++b) {
    const auto [i, j] = batch[b];
    const Observation& z = observations[i];
    Eigen::Matrix<double, 2, 3> hx;
    Eigen::Matrix2d hm;
    const Eigen::Vector3d landmark = mu_.segment<3>(3 + 3 * j);
    const Eigen::Vector2d zhat = Measure(pose, landmark.head<2>(), base_from_sensor, &hx, &hm);
    h.block<2, 3>(3 * b, 0) = hx;
    h.block<2, 2>(3 * b, 3 + 3 * b) = hm;
    h(3 * b + 2, 3 + 3 * b + 2) = 1.0;
    nu.segment<3>(3 * b) << z.range_m - zhat(0), AngleDifference(z.bearing_rad, zhat(1)), z.signature_m - landmark(2);
    r_diag.segment<3>(3 * b) << noise[i].range2, noise[i].bearing2, noise[i].signature2;
    ++landmarks_[j].observations;
  }
  Eigen::MatrixXd p_tt(t, t);
  for (int c = 0; c < t; ++c) p_tt.row(c) = c_full.row(columns[c]);
  Eigen::MatrixXd s = h * p_tt * h.transpose();
  s.diagonal() += r_diag;
  const Eigen::MatrixXd pht = c_full * h.transpose();  // P H^T, dim x k
  const Eigen::LLT<Eigen::MatrixXd> llt(s);
  SWS_CHECK(llt.info() == Eigen::Success, "EkfSlam::Update: innovation covariance is not positive definite");
  mu_.head(dim_) += pht * llt.solve(nu);
  mu_(2) = WrapAngle(mu_(2));
  // P -= (P H^T) S^-1 (P H^T)^T as a symmetric rank-k update on the lower triangle: with
  // S = L L^T, W = L^-1 (P H^T)^T and P -= W^T W.
  const Eigen::MatrixXd w = llt.matrixL().solve(pht.transpose());
  p_.topLeftCorner(dim_, dim_).selfadjointView<Eigen::Lower>().rankUpdate(w.transpose(), -1.0);
}

void EkfSlam::InitialiseMovedLandmarks(const std::vector<Observation>& observations, const Association& a,
                                       const std::vector<int>& moved_from_observation, const Rigid2d& base_from_sensor) {
  // (3) without an anchor: initialised from the observation at the updated pose; its signature
  // fuses the prior's with the observation's.
  for (int i : moved_from_observation) {
    const PriorLandmark& prior = prior_[-1 - a.assigned[i]];
    AddFromObservation(observations[i], a.noise[i], base_from_sensor);
    const int r = dim_ - 1;
    const double v1 = prior.landmark.signature_sigma_m * prior.landmark.signature_sigma_m, vz = a.noise[i].signature2;
    mu_(r) = (prior.landmark.signature_m * vz + observations[i].signature_m * v1) / (v1 + vz);
    p_(r, r) = v1 * vz / (v1 + vz);
    landmarks_.push_back({prior.landmark.id, 1, {prior.landmark.id, ""}});
  }
}

void EkfSlam::UpdateCandidates(const std::vector<Observation>& observations, const std::vector<Noise>& noise,
                               const std::vector<int>& unmatched, const Rigid2d& base_from_sensor, EkfSlamUpdateStats* stats) {
  // Prior-free: candidates, matched by map-frame distance at the updated pose.
  if (!unmatched.empty()) {
    const Rigid2d map_from_sensor_now = Pose() * base_from_sensor;
    std::vector<bool> touched(candidates_.size(), false);
    for (int i : unmatched) {
      const Observation& z = observations[i];
      const Eigen::Vector2d p = map_from_sensor_now * Eigen::Vector2d(z.range_m * std::cos(z.bearing_rad), z.range_m * std::sin(z.bearing_rad));
      int best = -1;
      double best_d2 = config_.candidate_match_radius_m * config_.candidate_match_radius_m;
      const double signature_gate = 3.0 * std::sqrt(2.0 * noise[i].signature2);
      for (int c = 0; c < static_cast<int>(candidates_.size()); ++c) {
        if (touched[c] || std::abs(candidates_[c].signature_m - z.signature_m) > signature_gate) continue;
        const double d2 = (candidates_[c].position_m - p).squaredNorm();
        if (d2 <= best_d2) {
          best_d2 = d2;
          best = c;
        }
      }
      if (best < 0) {
        candidates_.push_back({p, z.signature_m, 0, travel_m_, updates_});
        touched.push_back(false);
        best = static_cast<int>(candidates_.size()) - 1;
      }
      Candidate& candidate = candidates_[best];
      touched[best] = true;
      ++candidate.sightings;
      candidate.position_m += (p - candidate.position_m) / candidate.sightings;
      candidate.signature_m += (z.signature_m - candidate.signature_m) / candidate.sightings;
      candidate.last_seen_travel_m = travel_m_;
      candidate.last_seen_update = updates_;
      if (candidate.sightings >= config_.candidate_min_sightings) {
        AddFromObservation(z, noise[i], base_from_sensor);
        landmarks_.push_back({next_id_++, candidate.sightings, {}});
        candidate.sightings = -1;  // promoted: removed below
        ++stats->added;
      } else {
        ++stats->candidate;
      }
    }
  }
  std::erase_if(candidates_, [&](const Candidate& c) {
    return c.sightings < 0 || travel_m_ - c.last_seen_travel_m > config_.candidate_max_travel_m ||
           updates_ - c.last_seen_update > config_.candidate_max_missed_updates;
  });
}

Rigid2d EkfSlam::Pose() const { return Rigid2d(mu_.head<2>(), mu_(2)); }

Eigen::Matrix3d EkfSlam::PoseCovariance() const { return p_.topLeftCorner<3, 3>().selfadjointView<Eigen::Lower>(); }

Eigen::MatrixXd EkfSlam::StateCovariance() const {
  return p_.topLeftCorner(dim_, dim_).selfadjointView<Eigen::Lower>();
}

LandmarkMap EkfSlam::Landmarks() const {
  LandmarkMap out;
  out.reserve(landmarks_.size());
  for (int j = 0; j < LandmarkCount(); ++j) {
    const int r = 3 + 3 * j;
    const Eigen::Matrix3d block = LandmarkBlock(j);
    Landmark l;
    l.id = landmarks_[j].id;
    l.position_m = mu_.segment<2>(r);
    l.covariance_m2 = block.topLeftCorner<2, 2>();
    l.signature_m = mu_(r + 2);
    l.signature_sigma_m = std::sqrt(std::max(0.0, block(2, 2)));
    l.observations = landmarks_[j].observations;
    out.push_back(l);
  }
  return out;
}

std::vector<EkfSlamLandmarkOrigin> EkfSlam::LandmarkOrigins() const {
  std::vector<EkfSlamLandmarkOrigin> out;
  for (const SlamLandmark& l : landmarks_) out.push_back(l.origin);
  return out;
}

LandmarkMap EkfSlam::RemainingPriorMap() const {
  LandmarkMap out;
  for (const PriorLandmark& p : prior_) {
    if (!p.moved) out.push_back(p.landmark);
  }
  return out;
}

}  // namespace sws::mapping
