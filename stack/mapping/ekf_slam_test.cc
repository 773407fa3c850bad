#include "stack/mapping/ekf_slam.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <set>

#include "stack/common/angle.h"
#include "stack/common/error.h"
#include "stack/common/random.h"

namespace sws::mapping {
namespace {

constexpr double kPi = std::numbers::pi;

struct Pole {
  Eigen::Vector2d position;
  double radius;
};

// Poles scattered on both sides of a circular road of radius 25 m, at least 2.5 m apart.
std::vector<Pole> MakeWorld(RandomStream& r, int count) {
  std::vector<Pole> poles;
  while (static_cast<int>(poles.size()) < count) {
    const double a = r.Uniform(-kPi, kPi);
    const double rho = 25.0 + (r.Bernoulli(0.5) ? 1 : -1) * r.Uniform(3.0, 9.0);
    const Eigen::Vector2d p(rho * std::cos(a), rho * std::sin(a));
    bool clear = true;
    for (const Pole& q : poles) clear = clear && (q.position - p).norm() >= 2.5;
    if (clear) poles.push_back({p, r.Uniform(0.05, 0.3)});
  }
  return poles;
}

struct DriveOptions {
  int laps = 2;
  double sigma_range_m = 0.05, sigma_bearing_rad = 0.01, sigma_signature_m = 0.02;
  double max_range_m = 15.0;
  double clutter_per_scan = 0;  // probability of one spurious detection per scan, uniform in the field of view
};

struct DriveResult {
  Rigid2d truth;
  Rigid2d dead_reckoning;
  std::vector<EkfSlamUpdateStats> stats;
};

const Rigid2d kBaseFromSensor(0.5, 0.2, 0.1);
const Eigen::Matrix3d kOdometryCovariance = Eigen::Vector3d(0.01 * 0.01, 0.005 * 0.005, 0.004 * 0.004).asDiagonal();

// A counter-clockwise drive around the road at 2 m/s, 10 Hz odometry and scans. Odometry
// increments carry noise of kOdometryCovariance; scans see poles ahead (180 deg) up to 15 m.
DriveResult Drive(EkfSlam& ekf, const std::vector<Pole>& poles, RandomStream& r, const DriveOptions& options,
                  const std::function<void(int, std::vector<Observation>&)>& edit = nullptr) {
  DriveResult out;
  out.truth = Rigid2d(25.0, 0.0, kPi / 2);
  out.dead_reckoning = out.truth;
  const double dt = 0.1, v = 2.0, w = v / 25.0;
  const int steps = static_cast<int>(options.laps * 2 * kPi * 25.0 / (v * dt));
  const Eigen::Matrix3d odometry_sqrt = kOdometryCovariance.llt().matrixL();
  for (int k = 0; k < steps; ++k) {
    // Exact arc of one step.
    const double dth = w * dt;
    const Rigid2d step(25.0 * std::sin(dth), 25.0 * (1 - std::cos(dth)), dth);
    out.truth = out.truth * step;
    const Eigen::Vector3d noise = odometry_sqrt * Eigen::Vector3d(r.Normal(), r.Normal(), r.Normal());
    const Rigid2d measured(step.translation() + noise.head<2>(), step.rotation() + noise(2));
    out.dead_reckoning = out.dead_reckoning * measured;
    ekf.Predict(measured, kOdometryCovariance);

    const Rigid2d sensor_from_map = (out.truth * kBaseFromSensor).inverse();
    std::vector<Observation> scan;
    for (const Pole& pole : poles) {
      const Eigen::Vector2d p = sensor_from_map * pole.position;
      const double range = p.norm(), bearing = std::atan2(p.y(), p.x());
      if (range > options.max_range_m || std::abs(bearing) > kPi / 2) continue;
      scan.push_back({range + options.sigma_range_m * r.Normal(),
                      WrapAngle(bearing + options.sigma_bearing_rad * r.Normal()),
                      pole.radius + options.sigma_signature_m * r.Normal()});
    }
    if (r.Bernoulli(options.clutter_per_scan)) {
      scan.push_back({r.Uniform(1.0, options.max_range_m), r.Uniform(-kPi / 2, kPi / 2), r.Uniform(0.02, 0.4)});
    }
    if (edit) edit(k, scan);
    out.stats.push_back(ekf.Update(scan, kBaseFromSensor));
  }
  return out;
}

EkfSlamConfig TestConfig() {
  EkfSlamConfig config;
  config.sigma_range_m = 0.05;
  config.sigma_bearing_rad = 0.01;
  config.sigma_signature_m = 0.02;
  return config;
}

const Eigen::Matrix3d kSmallPrior = Eigen::Vector3d(1e-6, 1e-6, 1e-8).asDiagonal();

int NearestPole(const std::vector<Pole>& poles, const Eigen::Vector2d& p) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(poles.size()); ++i) {
    if ((poles[i].position - p).norm() < (poles[best].position - p).norm()) best = i;
  }
  return best;
}

EkfSlamUpdateStats Sum(const std::vector<EkfSlamUpdateStats>& all) {
  EkfSlamUpdateStats s;
  for (const EkfSlamUpdateStats& x : all) {
    s.discarded += x.discarded;
    s.updated += x.updated;
    s.moved_from_prior += x.moved_from_prior;
    s.anchored += x.anchored;
    s.candidate += x.candidate;
    s.added += x.added;
  }
  return s;
}

}  // namespace

TEST(EkfSlam, MeasurementJacobiansMatchNumericalDifferentiation) {
  RandomStream r(1, "jacobians");
  const double h = 1e-6;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d pose(r.Uniform(-20, 20), r.Uniform(-20, 20), r.Uniform(-kPi, kPi));
    const Eigen::Vector2d landmark = pose.head<2>() + Eigen::Vector2d(r.Uniform(-10, 10), r.Uniform(-10, 10));
    Eigen::Matrix<double, 2, 3> hx;
    Eigen::Matrix2d hm;
    EkfSlam::Measure(pose, landmark, kBaseFromSensor, &hx, &hm);
    const auto diff = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return Eigen::Vector2d(a(0) - b(0), AngleDifference(a(1), b(1)));
    };
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d plus = pose, minus = pose;
      plus(i) += h;
      minus(i) -= h;
      const Eigen::Vector2d d = diff(EkfSlam::Measure(plus, landmark, kBaseFromSensor),
                                     EkfSlam::Measure(minus, landmark, kBaseFromSensor)) / (2 * h);
      EXPECT_LT((hx.col(i) - d).norm(), 1e-6) << "pose column " << i;
    }
    for (int i = 0; i < 2; ++i) {
      Eigen::Vector2d plus = landmark, minus = landmark;
      plus(i) += h;
      minus(i) -= h;
      const Eigen::Vector2d d = diff(EkfSlam::Measure(pose, plus, kBaseFromSensor),
                                     EkfSlam::Measure(pose, minus, kBaseFromSensor)) / (2 * h);
      EXPECT_LT((hm.col(i) - d).norm(), 1e-6) << "landmark column " << i;
    }
  }
}

TEST(EkfSlam, PriorFreeLoopRecoversPolesWithinTheirCovarianceAndBeatsDeadReckoning) {
  RandomStream r(2, "loop");
  const std::vector<Pole> poles = MakeWorld(r, 60);
  EkfSlamConfig config = TestConfig();
  config.add_unmatched = true;
  EkfSlam ekf(Rigid2d(25.0, 0.0, kPi / 2), kSmallPrior, config);
  DriveOptions options;
  options.clutter_per_scan = 0.3;  // spurious detections, never at the same place twice
  const DriveResult drive = Drive(ekf, poles, r, options);

  const double error = (ekf.Pose().translation() - drive.truth.translation()).norm();
  const double dead_reckoning_error = (drive.dead_reckoning.translation() - drive.truth.translation()).norm();
  EXPECT_GT(dead_reckoning_error, 2.0) << "the drive must be hard enough to need SLAM";
  EXPECT_LT(error, dead_reckoning_error / 5) << "dead reckoning " << dead_reckoning_error;
  // Final pose within its 3-sigma ellipse (chi-square, 3 dof, 99.7 %: 14.2).
  Eigen::Vector3d e;
  e << ekf.Pose().translation() - drive.truth.translation(), AngleDifference(ekf.Pose().rotation(), drive.truth.rotation());
  EXPECT_LT(e.dot(ekf.PoseCovariance().ldlt().solve(e)), 14.2);

  // Every map landmark is a distinct true pole, near it within its covariance; clutter is absent.
  const LandmarkMap map = ekf.Landmarks();
  std::set<int> matched;
  int inside = 0;
  double nees_sum = 0;
  for (const Landmark& l : map) {
    const int p = NearestPole(poles, l.position_m);
    const Eigen::Vector2d d = l.position_m - poles[p].position;
    EXPECT_LT(d.norm(), 0.5) << "landmark " << l.id << " is no pole (clutter or a duplicate)";
    EXPECT_TRUE(matched.insert(p).second) << "pole " << p << " is in the map twice";
    const double nees = d.dot(l.covariance_m2.ldlt().solve(d));
    nees_sum += nees;
    inside += nees <= 11.8;  // chi-square, 2 dof, 3 sigma (99.73 %)
  }
  ASSERT_GT(map.size(), 40u);
  // Every pole the drive passed within sight of is mapped.
  int visible = 0;
  for (const Pole& pole : poles) visible += std::abs(pole.position.norm() - 25.0) < 15.0 - 1.0;
  EXPECT_GE(static_cast<int>(map.size()), visible - 2);
  EXPECT_GE(inside, static_cast<int>(0.95 * map.size()));
  EXPECT_LT(nees_sum / map.size(), 4.0) << "mean landmark NEES (2 for a consistent filter)";

  const EkfSlamUpdateStats s = Sum(drive.stats);
  EXPECT_EQ(s.added, static_cast<int>(map.size()));
  EXPECT_EQ(s.moved_from_prior, 0);
  EXPECT_GT(s.updated, 20 * s.added);
  EXPECT_GT(s.candidate, static_cast<int>(drive.stats.size()) / 5) << "the clutter went to candidates";
}

TEST(EkfSlam, PriorMapIsCorrectedAnchorsPinAndStrayObservationsAreDiscarded) {
  RandomStream r(3, "prior");
  const std::vector<Pole> poles = MakeWorld(r, 60);
  // M_v1: every pole, shifted by a common bias plus noise, with a covariance that admits it.
  LandmarkMap v1;
  const Eigen::Vector2d bias(0.6, -0.4);
  for (int i = 0; i < static_cast<int>(poles.size()); ++i) {
    Landmark l;
    l.id = 100 + i;
    l.position_m = poles[i].position + bias + 0.2 * Eigen::Vector2d(r.Normal(), r.Normal());
    l.covariance_m2 = Eigen::Matrix2d::Identity();
    l.signature_m = poles[i].radius;
    l.signature_sigma_m = 0.03;
    v1.push_back(l);
  }
  // The pole the drive sees first, and one by nearest position, tagged with their true positions.
  int first = 0;
  for (int i = 0; i < static_cast<int>(poles.size()); ++i) {
    if (poles[i].position.y() > 0 && poles[i].position.x() > 15 && poles[i].position.x() < 35 &&
        (first == 0 || poles[i].position.y() < poles[first].position.y())) {
      first = i;
    }
  }
  const int far = NearestPole(poles, Eigen::Vector2d(-25, 0));
  std::vector<Anchor> anchors = {{poles[first].position, 0.02, 100 + first, "first"},
                                 {poles[far].position, 0.02, -1, "far"}};

  EkfSlam ekf(Rigid2d(25.0, 0.0, kPi / 2), kSmallPrior, TestConfig());
  ekf.SetPriorMap(v1, anchors);
  DriveOptions options;
  options.laps = 1;
  int stray_discarded = 0;
  std::vector<EkfSlamUpdateStats> stray_stats;
  const DriveResult drive = Drive(ekf, poles, r, options, [&](int k, std::vector<Observation>& scan) {
    if (k % 50 == 7) scan.push_back({7.0, 0.3, 0.9});  // a pole that is not there
  });
  for (int k = 0; k < static_cast<int>(drive.stats.size()); ++k) {
    if (k % 50 == 7) stray_discarded += drive.stats[k].discarded >= 1;
  }
  EXPECT_GE(stray_discarded, static_cast<int>(drive.stats.size() / 50) - 1);

  const EkfSlamUpdateStats s = Sum(drive.stats);
  EXPECT_GT(s.moved_from_prior, 40);
  EXPECT_EQ(s.anchored, 2);
  EXPECT_GT(s.updated, 20 * s.moved_from_prior);
  EXPECT_EQ(s.added, 0);
  EXPECT_EQ(s.candidate, 0);
  EXPECT_EQ(ekf.LandmarkCount() + static_cast<int>(ekf.RemainingPriorMap().size()), static_cast<int>(v1.size()));

  // Refined positions beat the biased prior, landmark for landmark on average.
  double v1_error = 0, v2_error = 0;
  const LandmarkMap map = ekf.Landmarks();
  const std::vector<EkfSlamLandmarkOrigin> origins = ekf.LandmarkOrigins();
  ASSERT_EQ(origins.size(), map.size());
  for (int j = 0; j < static_cast<int>(map.size()); ++j) {
    ASSERT_EQ(origins[j].prior_id, map[j].id);
    const int i = map[j].id - 100;
    v1_error += (v1[i].position_m - poles[i].position).norm();
    v2_error += (map[j].position_m - poles[i].position).norm();
    if (i == first) {
      EXPECT_EQ(origins[j].anchor_name, "first");
      EXPECT_LT((map[j].position_m - anchors[0].position_m).norm(), 3 * 0.02 * std::sqrt(2.0));
    }
    if (i == far) {
      EXPECT_EQ(origins[j].anchor_name, "far");
      EXPECT_LT((map[j].position_m - anchors[1].position_m).norm(), 0.3);
    }
  }
  EXPECT_LT(v2_error, 0.25 * v1_error) << "mean v1 error " << v1_error / map.size() << " m";
}

TEST(EkfSlam, AnAnchorOnAnUnknownIdOrNearNothingIsAnInputError) {
  EkfSlam ekf(Rigid2d(), kSmallPrior, TestConfig());
  Landmark l;
  l.id = 4;
  l.position_m = {10, 0};
  try {
    ekf.SetPriorMap({l}, {{{10, 0}, 0.1, 7, "corner of 4th and Vine"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corner of 4th and Vine"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ekf.SetPriorMap({l}, {{{20, 0}, 0.1, -1, "nowhere"}}), InputError);
  EXPECT_THROW(ekf.SetPriorMap({l}, {{{10, 0}, 0.1, 4, "a"}, {{10, 0.1}, 0.1, -1, "b"}}), InputError);
  EXPECT_THROW(ekf.SetPriorMap({l, l}, {}), InputError);
  EXPECT_NO_THROW(ekf.SetPriorMap({l}, {{{10.5, 0}, 0.1, -1, "near"}}));
}

TEST(EkfSlam, TwoObservationsCannotTakeOneLandmark) {
  EkfSlamConfig config = TestConfig();
  EkfSlam ekf(Rigid2d(), kSmallPrior, config);
  Landmark l;
  l.id = 1;
  l.position_m = {10, 0};
  l.covariance_m2 = Eigen::Matrix2d::Identity() * 0.01;
  l.signature_m = 0.1;
  ekf.SetPriorMap({l});
  const Observation z{10.0, 0.0, 0.1};
  const EkfSlamUpdateStats first = ekf.Update({z, z}, Rigid2d());
  EXPECT_EQ(first.moved_from_prior, 1);
  EXPECT_EQ(first.discarded, 1);
  const EkfSlamUpdateStats second = ekf.Update({z, z}, Rigid2d());
  EXPECT_EQ(second.updated, 1);
  EXPECT_EQ(second.discarded, 1);
  EXPECT_EQ(ekf.LandmarkCount(), 1);
}

TEST(EkfSlam, SameInputGivesBitIdenticalOutput) {
  const auto run = [] {
    RandomStream r(4, "determinism");
    const std::vector<Pole> poles = MakeWorld(r, 40);
    EkfSlamConfig config = TestConfig();
    config.add_unmatched = true;
    EkfSlam ekf(Rigid2d(25.0, 0.0, kPi / 2), kSmallPrior, config);
    DriveOptions options;
    options.laps = 1;
    options.clutter_per_scan = 0.3;
    Drive(ekf, poles, r, options);
    return std::make_pair(ekf.StateMean(), ekf.StateCovariance());
  };
  const auto a = run(), b = run();
  ASSERT_EQ(a.first.size(), b.first.size());
  EXPECT_TRUE((a.first.array() == b.first.array()).all());
  EXPECT_TRUE((a.second.array() == b.second.array()).all());
}

}  // namespace sws::mapping
