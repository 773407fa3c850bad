// The map-refinement EKF SLAM of the paper's section 4.3: state mu = [x, y, theta, m_1, ..., m_n]
// with m_i = (x_i, y_i, s_i) (position and signature) and the full covariance of Eq. 15. An
// optional prior map M_v1 (Eq. 14) takes part in the maximum-likelihood correspondence (MLC);
// each observation then has one of the paper's three outcomes: (1) discarded, (2) an EKF update
// on a landmark of M_v2 (the filter's own), (3) a landmark of M_v1 moved into M_v2, initialised
// from the observation or, when it is tagged by an anchor, at the anchor's position. Without a
// prior map (config.add_unmatched) unmatched observations become candidates that enter the state
// after candidate_min_sightings consistent sightings, so clutter does not pollute it.
//
// Motion-model independent: Predict takes an odometry increment in the previous body frame with
// its covariance; Update takes range-bearing-signature observations in a sensor frame.
// Deterministic: the same calls give bit-identical results.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/mapping/landmark.h"

namespace sws::mapping {

struct EkfSlamConfig {
  // Observation noise, used where an Observation leaves its own sigma at 0.
  double sigma_range_m = 0.3;
  double sigma_bearing_rad = 0.02;
  double sigma_signature_m = 0.05;
  // Observations beyond this range are ignored (outcome 1).
  double max_range_m = 1000.0;
  // MLC gate on the squared Mahalanobis distance over (range, bearing, signature), 3 degrees of
  // freedom: 11.34 is the chi-square 99 % point. A correspondence outside it is discarded.
  double association_gate = 11.34;
  // Prior-free mode: an observation farther than this (squared Mahalanobis) from every landmark
  // counts as new; one between the two gates is ambiguous and discarded.
  double new_landmark_gate = 30.0;
  bool add_unmatched = false;
  int candidate_min_sightings = 3;          // sightings before a candidate enters the state
  double candidate_match_radius_m = 0.5;    // map-frame distance to merge a sighting into a candidate
  // A candidate unseen over this much travel, or over this many updates, is dropped.
  double candidate_max_travel_m = 10.0;
  int candidate_max_missed_updates = 20;
  // Outcome (3) without an anchor: true, the M_v1 landmark enters M_v2 with its mean and
  // covariance and the observation updates it (the paper's "removed from M_v1 and added to
  // M_v2"); false, it is initialised from the observation alone.
  bool moved_keeps_prior = true;
  // An Anchor with landmark_id -1 tags the nearest M_v1 landmark within this distance.
  double anchor_match_radius_m = 2.0;

  template <class A>
  void Visit(A& a) {
    a("sigma_range_m", sigma_range_m, {1e-6, 100.0});
    a("sigma_bearing_rad", sigma_bearing_rad, {1e-9, 3.2});
    a("sigma_signature_m", sigma_signature_m, {1e-6, 100.0});
    a("max_range_m", max_range_m, {0.0, 1e6});
    a("association_gate", association_gate, {0.0, 1e6});
    a("new_landmark_gate", new_landmark_gate, {0.0, 1e6});
    a("add_unmatched", add_unmatched);
    a("candidate_min_sightings", candidate_min_sightings, {1, 1000});
    a("candidate_match_radius_m", candidate_match_radius_m, {0.0, 100.0});
    a("candidate_max_travel_m", candidate_max_travel_m, {0.0, 1e6});
    a("candidate_max_missed_updates", candidate_max_missed_updates, {0, 1000000});
    a("anchor_match_radius_m", anchor_match_radius_m, {0.0, 1000.0});
    a("moved_keeps_prior", moved_keeps_prior);
  }
};

// One pole seen in one scan, polar in the sensor frame (REP-103: bearing 0 = sensor x, CCW).
struct Observation {
  double range_m = 0.0;
  double bearing_rad = 0.0;
  double signature_m = 0.0;  // radius
  // 0: use the config's.
  double sigma_range_m = 0.0;
  double sigma_bearing_rad = 0.0;
  double sigma_signature_m = 0.0;
};

// What happened to the observations of one Update (the paper's three outcomes and the
// prior-free extras). Every observation is counted once among discarded, updated,
// moved_from_prior, candidate and added.
struct EkfSlamUpdateStats {
  int discarded = 0;         // outcome 1: no correspondence within the gate, ambiguous, or lost a conflict
  int updated = 0;           // outcome 2: EKF update on an M_v2 landmark
  int moved_from_prior = 0;  // outcome 3: an M_v1 landmark moved into M_v2
  int anchored = 0;          // of moved_from_prior, those placed at their anchor
  int candidate = 0;         // prior-free: started or extended a candidate
  int added = 0;             // prior-free: a candidate reached its sightings and entered M_v2
};

// Where a landmark of M_v2 came from.
struct EkfSlamLandmarkOrigin {
  int prior_id = -1;        // the M_v1 landmark's id; -1 when built from scratch
  std::string anchor_name;  // non-empty when placed at an anchor
};

class EkfSlam {
 public:
  // initial_covariance: of (x, y, theta) of map_from_base.
  EkfSlam(const Rigid2d& map_from_base, const Eigen::Matrix3d& initial_covariance, const EkfSlamConfig& config = {});

  // Eq. 14: the prior map M_v1 (means and covariances) and the anchors that tag some of its
  // landmarks (by landmark_id, or the nearest within anchor_match_radius_m). Replaces any earlier
  // prior. Throws InputError naming the anchor when its id is unknown, nothing is near it, or two
  // anchors tag one landmark; and on duplicate landmark ids.
  void SetPriorMap(const LandmarkMap& prior, const std::vector<Anchor>& anchors = {});

  // Where the prior map's frame sits in the filter's: M_v1 positions are mapped through it
  // before association. M_v1 was built from a GPS-registered trajectory whose error drifts
  // slowly; once anchors have pulled the filter into the true frame, the caller passes the
  // current offset between the filter's pose and the v1 trajectory's (identity by default).
  void SetPriorFrame(const Rigid2d& state_from_prior) { state_from_prior_ = state_from_prior; }
  // Motion: previous_from_current is the body's motion since the last Predict, in the previous
  // body frame, with the covariance of (x, y, theta) of that increment.
  void Predict(const Rigid2d& previous_from_current, const Eigen::Matrix3d& covariance);

  // The observations of one scan, taken at the current pose. All of them are associated against
  // the same state (MLC with mutual exclusion: no two observations take one landmark), then
  // applied in one batched EKF update.
  EkfSlamUpdateStats Update(const std::vector<Observation>& observations, const Rigid2d& base_from_sensor);

  Rigid2d Pose() const;                   // map_from_base
  Eigen::Matrix3d PoseCovariance() const;
  // M_v2: position, 2x2 covariance block, signature, observations. Ids: the M_v1 id for
  // landmarks from the prior, otherwise fresh ids above every prior id.
  LandmarkMap Landmarks() const;
  // Parallel to Landmarks().
  std::vector<EkfSlamLandmarkOrigin> LandmarkOrigins() const;
  // M_v1 landmarks not yet moved into M_v2.
  LandmarkMap RemainingPriorMap() const;
  int LandmarkCount() const { return static_cast<int>(landmarks_.size()); }
  int CandidateCount() const { return static_cast<int>(candidates_.size()); }
  // Full state mean and covariance (3 + 3n), for tests and diagnostics.
  Eigen::VectorXd StateMean() const { return mu_.head(dim_); }
  Eigen::MatrixXd StateCovariance() const;

  // The measurement model h(pose, landmark) = (range, bearing) of a landmark position seen from
  // the sensor, and its Jacobians with respect to (x, y, theta) and (m_x, m_y); public so tests
  // can check them numerically.
  static Eigen::Vector2d Measure(const Eigen::Vector3d& pose, const Eigen::Vector2d& landmark,
                                 const Rigid2d& base_from_sensor, Eigen::Matrix<double, 2, 3>* h_pose = nullptr,
                                 Eigen::Matrix2d* h_landmark = nullptr);

 private:
  struct PriorLandmark {
    Landmark landmark;
    int anchor = -1;  // index into anchors_
    bool moved = false;
  };
  struct SlamLandmark {
    int id = 0;
    int observations = 0;
    EkfSlamLandmarkOrigin origin;
  };
  struct Candidate {
    Eigen::Vector2d position_m;
    double signature_m = 0.0;
    int sightings = 0;
    double last_seen_travel_m = 0.0;
    int64_t last_seen_update = 0;
  };
  struct Noise {
    double range2, bearing2, signature2;
  };

  Noise NoiseOf(const Observation& z) const;
  // Update's steps. Association: each observation's noise, whether it is in range, its smallest
  // squared Mahalanobis distance to any landmark, and the landmark it was given (MLC with mutual
  // exclusion over M_v2 and the unmoved M_v1; target >= 0 an M_v2 index, -1 - k the M_v1 one).
  struct Association {
    std::vector<Noise> noise;
    std::vector<bool> usable;
    std::vector<double> min_d2;
    std::vector<int> assigned;
    std::vector<bool> has_assignment;
  };
  Association Associate(const std::vector<Observation>& observations, const Rigid2d& base_from_sensor) const;
  // Outcomes (1)-(3) per observation: discarded, (2) into the batch, (3) moved v1 landmarks
  // (entering at their anchor, with their own covariance, or from the observation later), or
  // unmatched for the candidates.
  void SortOutcomes(const Association& a, std::vector<std::pair<int, int>>* batch, std::vector<int>* moved_from_observation,
                    std::vector<int>* unmatched, EkfSlamUpdateStats* stats);
  // (2): one EKF update over every (observation, M_v2 landmark) of the batch.
  void BatchUpdate(const std::vector<Observation>& observations, const std::vector<Noise>& noise,
                   const std::vector<std::pair<int, int>>& batch, const Rigid2d& base_from_sensor);
  // (3) without an anchor: the v1 landmarks that enter from their observation at the updated pose.
  void InitialiseMovedLandmarks(const std::vector<Observation>& observations, const Association& a,
                                const std::vector<int>& moved_from_observation, const Rigid2d& base_from_sensor);
  // Prior-free: the unmatched observations matched to candidates, promoted after enough sightings.
  void UpdateCandidates(const std::vector<Observation>& observations, const std::vector<Noise>& noise,
                        const std::vector<int>& unmatched, const Rigid2d& base_from_sensor, EkfSlamUpdateStats* stats);
  // Grows the storage of mu_ and P_ to hold `dim` states.
  void Reserve(int dim);
  // Adds a landmark from an observation at the current pose (inverse measurement model with its
  // cross-covariance), or at a fixed position with a covariance uncorrelated with the state.
  void AddFromObservation(const Observation& z, const Noise& noise, const Rigid2d& base_from_sensor);
  void AddAt(const Eigen::Vector2d& position_m, const Eigen::Matrix2d& covariance, double signature_m,
             double signature_variance);
  // Column c of the symmetric P (only its lower triangle is stored) into out (length dim_).
  void FullColumn(int c, Eigen::Ref<Eigen::VectorXd> out) const;
  Eigen::Matrix3d LandmarkBlock(int i) const;                  // P_{m_i m_i}
  Eigen::Matrix3d PoseLandmarkBlock(int i) const;              // P_{x m_i}

  EkfSlamConfig config_;
  int dim_ = 3;                // 3 + 3n
  Eigen::VectorXd mu_;         // capacity >= dim_
  Eigen::MatrixXd p_;          // capacity >= dim_; lower triangle of the leading dim_ x dim_ block
  std::vector<SlamLandmark> landmarks_;
  std::vector<PriorLandmark> prior_;
  Rigid2d state_from_prior_;
  std::vector<Anchor> anchors_;
  std::vector<Candidate> candidates_;
  int next_id_ = 0;
  double travel_m_ = 0.0;
  int64_t updates_ = 0;
};

}  // namespace sws::mapping
