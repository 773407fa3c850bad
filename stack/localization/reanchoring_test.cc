#include "stack/localization/reanchoring.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sws::localization {
namespace {

// Two rows of poles 3 m either side of a straight sidewalk, every 5 m, of three radii.
std::vector<MapLandmark> Row() {
  std::vector<MapLandmark> out;
  for (int i = 0; i < 40; ++i) {
    MapLandmark l;
    l.id = i;
    l.mean = Eigen::Vector3d(2.5 * (i / 2) * 2.0, i % 2 ? 3.0 : -3.0, 0.05 + 0.07 * (i % 3));
    l.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal();
    out.push_back(l);
  }
  return out;
}

const Eigen::Matrix3d kQ = Eigen::Vector3d(0.05 * 0.05, 0.02 * 0.02, 0.03 * 0.03).asDiagonal();
const SensorView kView{0.0, 8.0, 4.71};

// The prior map as a particle holds it, associated by maximum likelihood inside the 99 % gate.
ParticleMap PriorMap(const LandmarkGrid& map) {
  ParticleMap out;
  out.landmark = [&map](int j) { return LandmarkState{map[j].mean, map[j].covariance}; };
  out.associate = [&map](const Rigid2d& sensor, const PoleMeasurement& z, const std::vector<int>& candidates, double* log_weight) {
    int best = -1;
    double best_weight = 0.0;
    for (int j : candidates) {
      const PoleLikelihood like = PoleWeight(z, PredictPole(sensor, map[j].mean), map[j].covariance, kQ);
      if (like.mahalanobis2 <= 11.34 && like.weight > best_weight) best = j, best_weight = like.weight;
    }
    *log_weight = best >= 0 ? std::log(best_weight) : -20.0;
    return best;
  };
  return out;
}

std::vector<PoleMeasurement> Scan(const LandmarkGrid& map, const Rigid2d& pose) {
  std::vector<PoleMeasurement> out;
  for (size_t j = 0; j < map.size(); ++j)
    if (kView.Sees(pose, map[j].mean)) out.push_back(PredictPole(pose, map[j].mean).z);
  return out;
}

struct Drive {
  Rigid2d truth, estimate, odometry;
  std::vector<Reanchoring::NearMiss> near_misses;
  std::vector<PoleMeasurement> last_scan;
};

// The chair drives `metres` along the row in 0.5 m steps from x = 10 with an estimate `offset`
// off the truth (a slip the odometry missed), never associating: every scan is remembered.
Drive DriveOff(Reanchoring& r, const LandmarkGrid& map, const Rigid2d& offset, double metres) {
  const ParticleMap particle = PriorMap(map);
  Drive d;
  d.truth = Rigid2d(10.0, 0.0, 0.0);
  r.Clear();
  for (double s = 0.0; s < metres; s += 0.5) {
    d.truth = d.truth * Rigid2d(0.5, 0.0, 0.0);
    d.odometry = d.odometry * Rigid2d(0.5, 0.0, 0.0);
    r.Travel(0.5);
    d.estimate = d.truth * offset;
    d.last_scan = Scan(map, d.truth);
    std::vector<const PoleMeasurement*> observations;
    for (const PoleMeasurement& z : d.last_scan) observations.push_back(&z);
    d.near_misses = r.NearMisses(d.estimate, observations, {}, kQ(2, 2), particle);
    r.Record(0, 4, !d.near_misses.empty(), false, d.odometry, Rigid2d(), observations);
  }
  return d;
}

TEST(Reanchoring, TakesThePoseThatExplainsTheScansSinceTheFix) {
  const LandmarkGrid map(Row());
  Reanchoring r(map, ReanchoringConfig{}, kView, 9.0);
  // 1.2 m behind the truth: every pole falls outside the gate, inside the near-miss radius.
  const Drive d = DriveOff(r, map, Rigid2d(-1.2, 0.0, 0.0), 4.0);
  ASSERT_FALSE(d.near_misses.empty());
  ASSERT_TRUE(r.Due(false, true, 6, true)) << "eight updates without an association";
  const std::optional<Rigid2d> pose = r.Hypothesis(d.near_misses, d.estimate, Rigid2d(), d.odometry, PriorMap(map));
  ASSERT_TRUE(pose.has_value());
  EXPECT_LT((pose->translation() - d.truth.translation()).norm(), 0.05);
  EXPECT_LT(std::abs(pose->rotation() - d.truth.rotation()), 0.011);
  EXPECT_FALSE(r.Due(false, true, 6, true)) << "a pose taken is a fix: the streak and the distance start again";
}

TEST(Reanchoring, NotTriedBeforeTheChairHasDrivenFromItsFixNorWhileItSeesTheMap) {
  const LandmarkGrid map(Row());
  ReanchoringConfig config;
  config.min_travel_m = 10.0;
  Reanchoring r(map, config, kView, 9.0);
  DriveOff(r, map, Rigid2d(-1.2, 0.0, 0.0), 4.0);
  EXPECT_FALSE(r.Due(true, true, 6, true)) << "4 m driven of the 10 m asked";
  Reanchoring ready(map, ReanchoringConfig{}, kView, 9.0);
  DriveOff(ready, map, Rigid2d(-1.2, 0.0, 0.0), 4.0);
  EXPECT_FALSE(ready.Due(false, false, 6, true)) << "the map's landmarks in view were seen";
  EXPECT_FALSE(ready.Due(false, true, 1, true)) << "one landmark expected is not enough";
  EXPECT_FALSE(ready.Due(false, true, 6, false)) << "no near miss to try";
}

TEST(Reanchoring, AHypothesisBeyondTheReachIsNotTaken) {
  const LandmarkGrid map(Row());
  ReanchoringConfig config;
  config.reach_m = 0.2;
  config.reach_per_m = 0.0;
  Reanchoring r(map, config, kView, 9.0);
  const Drive d = DriveOff(r, map, Rigid2d(-1.2, 0.0, 0.0), 4.0);
  ASSERT_TRUE(r.Due(false, true, 6, true));
  EXPECT_FALSE(r.Hypothesis(d.near_misses, d.estimate, Rigid2d(), d.odometry, PriorMap(map)).has_value())
      << "the true pose lies 1.2 m from the estimate, the reach is 0.2 m";
}

}  // namespace
}  // namespace sws::localization
