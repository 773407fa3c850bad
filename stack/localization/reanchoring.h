// Re-anchoring of the pole particle filter (sensor resetting, Lenser and Veloso 2000): a wheel
// slip or a long coast can leave the whole particle set off by more than the association gate,
// so that no particle ever associates again. It is tried when the most likely particle
// associated nothing for after_updates updates with observations (or the chair is lost), an
// observation lies within the near-miss radius of a map landmark of the same signature (the
// radius grows with the distance driven since the last fix, as the odometry drifts), and most of
// the distinct landmarks expected in view over the health window (at least min_expected of them:
// one pole the lidar misses is not enough) went unseen. Each near miss, at headings around the
// most likely particle's, gives a hypothesis: the pose that makes it an exact sighting. A
// hypothesis is tested against every scan since the filter last had a fix, carried to it by the
// odometry; the best one is taken only if it explains at least min_landmarks distinct landmarks,
// more than the present estimate does (an unmapped pole beside a mapped one explains one), and at
// least min_seen of those it expects in view (a pose that lines up two poles by chance expects
// many more it never sees). Nothing is tried before the chair has driven min_travel_m since its
// last fix: odometry cannot drift while the chair stands, but a crowd around it can hide every
// pole and stand where a hypothesis wants poles. For the same reason a hypothesis farther from
// the estimate than reach_m plus reach_per_m of the distance driven since the fix is not taken
// (among 160 people, 1.3 m after a stop, one lay 1.9 m off).
// A set can also lock onto a wrong pose that still explains some sightings: started among poles
// 0.7 m apart with half of them unmapped, a pose one pole along explains the unmapped pole by the
// mapped one behind it, and no particle is left where the truth is. So while the most likely
// particle keeps leaving sightings unexplained that have near misses (ambiguity_after_updates
// updates in a row), the same hypotheses are tested against the last `memory` scans, fixes or
// not, and one within radius_m of the estimate is taken when it explains more distinct landmarks
// over them than the estimate does and a higher weight (Eq. 20 over every sighting in them, the
// clutter weight for those unexplained), and min_landmarks, min_seen as above: one more distinct
// landmark bought with fewer sightings explained is no better evidence than the estimate (tuning
// world 2 with every landmark: without the weight, five such trades in a run, 0.07 -> 0.62 m).
// This class keeps the scans since the last fix and the recent ones, and decides; the filter redraws its particles
// around the pose it returns (pole_particle_filter.h).
#pragma once

#include <deque>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/localization/landmark_grid.h"
#include "stack/localization/pole_observation.h"

namespace sws::localization {

// The keys keep the filter's flat `recovery_*` names: PoleParticleFilterConfig visits these as
// its own.
struct ReanchoringConfig {
  int after_updates = 3;
  int min_expected = 2;          // distinct landmarks expected (and mostly unseen) over the window
  double min_travel_m = 1.0;     // driven since the last fix (odometry)
  double reach_m = 0.5;          // a hypothesis' distance from the estimate, at most ...
  double reach_per_m = 0.5;      // ... plus this per metre driven since the last fix
  double radius_m = 1.5;         // the near-miss radius right after a fix ...
  double radius_growth = 0.05;   // ... growing by this per metre driven without one ...
  double radius_max_m = 5.0;     // ... up to this
  int min_landmarks = 3;         // distinct landmarks a hypothesis must explain
  double heading_span_rad = 0.1;  // hypotheses at headings within this of the estimate's
  double heading_step_rad = 0.02;
  double min_seen = 0.5;         // of the distinct landmarks a hypothesis expects in view, the share it must explain
  int memory = 20;               // scans kept since the last fix, at most ...
  double scan_spacing_m = 0.1;   // ... each this far from the one before (a standing chair keeps one view of the people around it)
  double fraction = 0.5;         // of the particles redrawn around a hypothesis taken; 0 turns re-anchoring off
  int ambiguity_after_updates = 3;  // updates in a row with unexplained near misses; 0: never tested while associating

  template <class A>
  void Visit(A& a) {
    a("recovery_after_updates", after_updates, {1, 100000});
    a("recovery_min_expected", min_expected, {1, 100000});
    a("recovery_min_travel_m", min_travel_m, {0.0, 1000.0});
    a("recovery_reach_m", reach_m, {0.0, 1000.0});
    a("recovery_reach_per_m", reach_per_m, {0.0, 1000.0});
    a("recovery_radius_m", radius_m, {0.0, 100.0});
    a("recovery_radius_growth", radius_growth, {0.0, 10.0});
    a("recovery_radius_max_m", radius_max_m, {0.0, 100.0});
    a("recovery_min_landmarks", min_landmarks, {1, 100000});
    a("recovery_heading_span_rad", heading_span_rad, {0.0, 3.2});
    a("recovery_heading_step_rad", heading_step_rad, {1e-4, 3.2});
    a("recovery_min_seen", min_seen, {0.0, 1.0});
    a("recovery_memory", memory, {1, 100000});
    a("recovery_scan_spacing_m", scan_spacing_m, {0.0, 100.0});
    a("recovery_fraction", fraction, {0.0, 1.0});
    a("recovery_ambiguity_after_updates", ambiguity_after_updates, {0, 100000});
  }
};

// The map as the most likely particle holds it: a landmark's estimate, and the association of
// an observation from a sensor pose among candidate landmarks (the filter's gate): the landmark
// (-1: none) and the observation's log weight (Eq. 20, or the clutter weight when unexplained).
struct ParticleMap {
  std::function<LandmarkState(int index)> landmark;
  std::function<int(const Rigid2d& map_from_sensor, const PoleMeasurement& z, const std::vector<int>& candidates,
                    double* log_weight)>
      associate;
};

class Reanchoring {
 public:
  // query_radius_m: how far from the sensor map landmarks are candidates; view: where landmarks
  // are expected in view.
  Reanchoring(const LandmarkGrid& map, const ReanchoringConfig& config, const SensorView& view, double query_radius_m);

  struct NearMiss {
    const PoleMeasurement* observation;
    int landmark;  // map index
  };

  void Clear();  // a start: no scans, no distance, no misses
  void Travel(double distance_m) { since_fix_m_ += distance_m; }

  // The near misses of one update: for each observation the most likely particle (sensor pose
  // `sensor`) did not explain, the map landmarks of its signature within the near-miss radius of
  // where it puts the pole that are not among `seen`. q_signature: the signature's measurement
  // variance.
  std::vector<NearMiss> NearMisses(const Rigid2d& sensor, const std::vector<const PoleMeasurement*>& unexplained,
                                   const std::vector<int>& seen, double q_signature, const ParticleMap& particle) const;

  // After an update: `fixed` (it associated while not lost) forgets the scans since the last
  // fix; otherwise the scan's observations are kept (odometry: the noise-free odometry pose now).
  // The miss streak counts updates with landmarks in view, near misses and no association.
  void Record(int associated, int expected, bool near_misses, bool fixed, const Rigid2d& odometry, const Rigid2d& base_from_sensor,
              const std::vector<const PoleMeasurement*>& observations);

  // Whether a re-anchoring is tried now: stuck (the miss streak, or lost), the map's landmarks
  // in view over the window mostly unseen (map_unseen, expected_over_window of them), driven far
  // enough since the fix, and near misses to try.
  bool Due(bool lost, bool map_unseen, int expected_over_window, bool near_misses) const;

  // The pose of the best hypothesis, if it passes (see above); estimate: the most likely
  // particle's pose, odometry: the noise-free odometry pose now. A pose returned is a fix.
  std::optional<Rigid2d> Hypothesis(const std::vector<NearMiss>& near_misses, const Rigid2d& estimate,
                                    const Rigid2d& base_from_sensor, const Rigid2d& odometry, const ParticleMap& particle);

  // Whether the estimate, while not lost, has left near misses unexplained long enough to test
  // the hypotheses against the recent scans (see above).
  bool AmbiguityDue(bool lost, bool near_misses) const;
  // The pose of a hypothesis that explains the recent scans better than the estimate, if any.
  std::optional<Rigid2d> Alternative(const std::vector<NearMiss>& near_misses, const Rigid2d& estimate,
                                     const Rigid2d& base_from_sensor, const Rigid2d& odometry, const ParticleMap& particle);

  const ReanchoringConfig& config() const { return config_; }

 private:
  // How well a pose explains the scans since the last fix, seen from the poses the odometry
  // gives back from `now` (the pose at the latest scan).
  struct Explanation {
    int explained = 0;      // distinct landmarks associated
    int expected = 0;       // distinct landmarks in view
    double log_weight = 0;  // summed over the observations
  };
  struct Scan {
    Rigid2d odometry, base_from_sensor;
    std::vector<PoleMeasurement> observations;
  };
  Explanation Explain(const std::deque<Scan>& scans, const Rigid2d& now, const Rigid2d& odometry, const ParticleMap& particle) const;
  // The hypothesis that best explains `scans`, with its explanation.
  std::pair<Rigid2d, Explanation> Best(const std::deque<Scan>& scans, const std::vector<NearMiss>& near_misses, const Rigid2d& estimate,
                                       const Rigid2d& base_from_sensor, const Rigid2d& odometry, const ParticleMap& particle) const;
  // Keeps the scan in `scans` if it lies scan_spacing_m from the last, at most `memory` of them.
  void Keep(std::deque<Scan>& scans, const Rigid2d& odometry, const Rigid2d& base_from_sensor,
            const std::vector<const PoleMeasurement*>& observations) const;
  void Forget();  // at a fix: no scans and no distance since it

  const LandmarkGrid& map_;
  ReanchoringConfig config_;
  SensorView view_;
  double query_radius_m_;
  std::deque<Scan> since_fix_;  // scans with observations since the estimate last associated while not lost
  double since_fix_m_ = 0.0;    // odometry distance since then
  int miss_streak_ = 0;         // updates in a row with near misses and no association
  std::deque<Scan> recent_;     // the last scans with observations, fixes or not
  int ambiguity_streak_ = 0;    // updates in a row with associations and unexplained near misses
};

}  // namespace sws::localization
