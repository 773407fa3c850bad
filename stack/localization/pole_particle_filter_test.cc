#include "stack/localization/pole_particle_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "stack/common/angle.h"

namespace sws::localization {
namespace {

// Two rows of poles along a 150 m sidewalk, 3 m either side, every 6 m, of three radii.
std::vector<MapLandmark> Sidewalk(double row_offset_m = 3.0, double spacing_m = 6.0, double shift_m = 0.0) {
  std::vector<MapLandmark> out;
  int id = 0;
  for (double x = 0; x <= 150; x += spacing_m) {
    for (double y : {-row_offset_m, row_offset_m}) {
      MapLandmark l;
      l.id = id;
      l.mean = Eigen::Vector3d(x + shift_m, y, 0.05 + 0.07 * (id % 3));
      l.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal();
      out.push_back(l);
      ++id;
    }
  }
  return out;
}

struct DriveResult {
  std::vector<double> position_error_m, heading_error_rad;
  std::vector<bool> lost;
  std::vector<Rigid2d> estimates;
};

// Drives 40 s along the sidewalk at 1 m/s with a gentle weave (heading 0.2 sin(t / 4 s), within
// 1.6 m of the centre line); odometry with 2 cm/s and 0.01 rad/s
// noise; every 0.1 s the poles within 8 m and 135 deg of straight ahead, with 3 cm, 0.01 rad and
// 1 cm noise, seen from the true pose in the true world. The filter starts `start_error` off.
// At step jump_step the chair is moved by `jump` (in its own frame) without the odometry knowing:
// a wheel slip the encoders and the gyro both miss. `visible` (step, index in truth) can hide poles.
// `speed` (step) can replace the 1 m/s, turn_noise_radps the odometry's 0.01 rad/s. `slip` (step)
// is the part of the odometry's distance the chair really drives; below 1 the odometry says it
// slips (WheelGyroOdometry's flag), as a wheel spinning on a curb lip does.
using Visibility = std::function<bool(int step, size_t index)>;
using Speed = std::function<double(int step)>;
DriveResult Drive(const std::vector<MapLandmark>& truth, const LandmarkGrid& map, const Rigid2d& start_error, uint64_t seed,
                  const PoleParticleFilterConfig& config = {}, int jump_step = -1, const Rigid2d& jump = Rigid2d(),
                  const Visibility& visible = nullptr, const Speed& speed = nullptr, double turn_noise_radps = 0.01,
                  const Speed& slip = nullptr) {
  RandomStream world(seed, "world");
  PoleParticleFilter filter(map, config, RandomStream(seed, "filter"));
  Rigid2d pose(0.0, 0.0, 0.0);
  filter.Initialize(pose * start_error, Eigen::Vector3d(0.25, 0.25, 0.01).asDiagonal());
  DriveResult run;
  const double dt = 0.1;
  for (int k = 0; k < 400; ++k) {
    const double v = speed ? speed(k) : 1.0, w = 0.05 * std::cos(k * dt / 4.0), driven = slip ? slip(k) : 1.0;
    pose = DriveArc(pose, v * driven, w, dt);
    if (k == jump_step) pose = pose * jump;
    filter.Predict(v + world.Normal(0, 0.02), w + world.Normal(0, turn_noise_radps), dt, driven < 1.0);
    std::vector<PoleMeasurement> seen;
    for (size_t i = 0; i < truth.size(); ++i) {
      if (visible && !visible(k, i)) continue;
      const PredictedPole p = PredictPole(pose, truth[i].mean);
      if (p.z(0) > 8.0 || std::abs(p.z(1)) > 2.36) continue;
      seen.push_back(p.z + PoleMeasurement(world.Normal(0, 0.03), world.Normal(0, 0.01), world.Normal(0, 0.01)));
    }
    filter.Update(seen, Rigid2d());
    const Rigid2d estimate = filter.MeanPose();
    run.estimates.push_back(estimate);
    run.position_error_m.push_back((estimate.translation() - pose.translation()).norm());
    run.heading_error_rad.push_back(std::abs(WrapAngle(estimate.rotation() - pose.rotation())));
    run.lost.push_back(filter.health().lost);
  }
  return run;
}

TEST(PoleParticleFilter, ConvergesFromAPerturbedStart) {
  const std::vector<MapLandmark> truth = Sidewalk();
  const LandmarkGrid map(truth);
  const DriveResult run = Drive(truth, map, Rigid2d(0.5, -0.4, 0.08), 61);
  // After 10 s every estimate is within 10 cm and 1 deg of the truth, and the filter is not lost.
  for (size_t k = 100; k < run.position_error_m.size(); ++k) {
    ASSERT_LT(run.position_error_m[k], 0.10) << "at " << k * 0.1 << " s";
    ASSERT_LT(run.heading_error_rad[k], 0.0175) << "at " << k * 0.1 << " s";
    ASSERT_FALSE(run.lost[k]) << "at " << k * 0.1 << " s";
  }
}

TEST(PoleParticleFilter, TheLostFlagRisesOnAWrongMapAndStaysDownOnTheRightOne) {
  const std::vector<MapLandmark> truth = Sidewalk();
  // A map of another street: rows 5 m out, poles 9 m apart, 4 m along.
  const LandmarkGrid wrong(Sidewalk(5.0, 9.0, 4.0)), right(truth);
  // Over 20 seeds, after 5 s: on the wrong map the flag is up more than 90 of the 350 updates on
  // every seed (102-350 measured) and more than 300 on at least 8 (9 measured). It is down where
  // the wrong estimate expects fewer than 2 of the wrong map's poles in view: coasting, by design
  // (a flag that held there, tried in the eighth session, stayed up after false alarms on accurate
  // poses through every stretch without mapped poles: 13.8 % of the time where it was 1.6 %, on
  // the validation worlds at half the landmarks). On the right map it never rises.
  int mostly_lost = 0;
  for (uint64_t seed = 62; seed < 82; ++seed) {
    const DriveResult bad = Drive(truth, wrong, Rigid2d(), seed);
    const int lost_after_5s = static_cast<int>(std::count(bad.lost.begin() + 50, bad.lost.end(), true));
    EXPECT_GT(lost_after_5s, 90) << "seed " << seed << ": of 350 updates";
    mostly_lost += lost_after_5s > 300;
    const DriveResult good = Drive(truth, right, Rigid2d(), seed);
    EXPECT_EQ(std::count(good.lost.begin(), good.lost.end(), true), 0) << "seed " << seed << ": on the right map";
  }
  EXPECT_GE(mostly_lost, 8) << "of 20 seeds lost for more than 300 of 350 updates";
}

TEST(PoleParticleFilter, ReanchorsAfterAnUnnoticedSlipOfOneAndAHalfMetres) {
  const std::vector<MapLandmark> truth = Sidewalk();
  const LandmarkGrid map(truth);
  // 1.5 m forward at 15 s: far outside the association gate of every particle (from 1.2 m the
  // filter finds its way back alone, its noise's mean no longer dragging it: 0.11 m at the end).
  const DriveResult run = Drive(truth, map, Rigid2d(), 64, {}, 150, Rigid2d(1.5, 0.0, 0.0));
  ASSERT_GT(run.position_error_m[152], 0.8);
  // Within 5 s the filter is back within 10 cm, and stays there.
  for (size_t k = 200; k < run.position_error_m.size(); ++k) ASSERT_LT(run.position_error_m[k], 0.10) << "at " << k * 0.1 << " s";
  PoleParticleFilterConfig no_recovery;
  no_recovery.recovery.fraction = 0.0;
  const DriveResult stuck = Drive(truth, map, Rigid2d(), 64, no_recovery, 150, Rigid2d(1.5, 0.0, 0.0));
  EXPECT_GT(stuck.position_error_m.back(), 0.8) << "without re-anchoring the filter should stay off";
}

// For 8 s the wheels spin on a curb lip: the chair drives 40 % of what the encoders count, and
// the odometry says it slips. The sightings teach the particles that ratio; the set's mean must
// keep it.
TEST(PoleParticleFilter, FollowsAWheelSlipTheSightingsReveal) {
  const std::vector<MapLandmark> truth = Sidewalk();
  const LandmarkGrid map(truth);
  const Speed slip = [](int step) { return step >= 150 && step < 230 ? 0.4 : 1.0; };
  for (uint64_t seed : {66, 67, 68}) {
    const DriveResult run = Drive(truth, map, Rigid2d(), seed, {}, -1, Rigid2d(), nullptr, nullptr, 0.01, slip);
    const double worst = *std::max_element(run.position_error_m.begin() + 150, run.position_error_m.begin() + 240);
    // Under 0.3 m (0.03-0.18 m; measured against the unslipped arc the noise took the learnt
    // ratio out again, and the worst was 4.5 m on each seed).
    EXPECT_LT(worst, 0.3) << "seed " << seed << ": worst error during the slip";
  }
}

// An unmapped pole 1 m from a mapped one of the same radius, and for 4 s nothing else in view (a
// truck parked along the curb): re-anchoring must not take the one pole for the other, which
// would move an accurate filter 1 m (it does so when one explained landmark is enough, and the
// landmarks it expects but does not see are not counted against it).
TEST(PoleParticleFilter, AnUnmappedPoleBesideAMappedOneDoesNotPullAnAccurateFilterOff) {
  const std::vector<MapLandmark> mapped = Sidewalk();
  std::vector<MapLandmark> truth = mapped;
  const auto twin = std::find_if(truth.begin(), truth.end(), [](const MapLandmark& l) {
    return l.mean.x() == 12.0 && l.mean.y() < 0;
  });
  MapLandmark unmapped = *twin;
  unmapped.mean.x() += 1.0;
  truth.push_back(unmapped);
  const LandmarkGrid map(mapped);
  const Visibility truck = [&](int step, size_t index) { return step < 100 || step >= 140 || index + 1 == truth.size(); };
  const DriveResult run = Drive(truth, map, Rigid2d(), 65, {}, -1, Rigid2d(), truck);
  for (size_t k = 100; k < run.position_error_m.size(); ++k) ASSERT_LT(run.position_error_m[k], 0.15) << "at " << k * 0.1 << " s";
  PoleParticleFilterConfig credulous;
  credulous.recovery.min_landmarks = 1;
  credulous.recovery.min_seen = 0.0;
  credulous.recovery.ambiguity_after_updates = 0;  // the test of the estimate against the recent scans would find the way back
  const DriveResult pulled = Drive(truth, map, Rigid2d(), 65, credulous, -1, Rigid2d(), truck);
  // The control: there the estimate sits between the two poses, 0.4-0.5 m off, until the truck
  // has gone.
  EXPECT_GT(*std::min_element(pulled.position_error_m.begin() + 125, pulled.position_error_m.begin() + 160), 0.3)
      << "the scene should be one that fools a re-anchoring that takes one landmark as proof";
}

// With the particles' own landmark updates (FastSLAM's map step) the filter stays on the map, but
// drifts within the landmarks' uncertainty: why the updates are off by default.
TEST(PoleParticleFilter, PeopleAroundAStoppedChairDoNotPullItOff) {
  // The chair stops at 10 s for 8 s and then drives on; from 10 to 19 s people stand around it
  // and hide every pole, standing like the mapped poles near it moved 1.4 m ahead, so a pose
  // 1.4 m ahead explains four mapped poles and the true one none.
  const std::vector<MapLandmark> mapped = Sidewalk();
  std::vector<MapLandmark> truth = mapped;
  for (const MapLandmark& l : mapped) {
    if (l.mean.x() != 6.0 && l.mean.x() != 12.0) continue;
    MapLandmark person = l;
    person.mean.x() += 1.4;
    truth.push_back(person);
  }
  const size_t people_from = mapped.size();
  const Visibility crowd = [&](int step, size_t index) {
    const bool crowded = step >= 100 && step < 190;
    return crowded == (index >= people_from);
  };
  const Speed stop = [](int step) { return step >= 100 && step < 180 ? 0.0 : 1.0; };
  const LandmarkGrid map(mapped);
  const DriveResult run = Drive(truth, map, Rigid2d(), 66, {}, -1, Rigid2d(), crowd, stop);
  for (size_t k = 100; k < run.position_error_m.size(); ++k) ASSERT_LT(run.position_error_m[k], 0.15) << "at " << k * 0.1 << " s";
  // The control, with re-anchoring allowed while standing and at any distance: pulled off.
  PoleParticleFilterConfig anywhere;
  anywhere.recovery.min_travel_m = 0.0;
  anywhere.recovery.reach_m = 100.0;
  const DriveResult pulled = Drive(truth, map, Rigid2d(), 66, anywhere, -1, Rigid2d(), crowd, stop);
  EXPECT_GT(*std::max_element(pulled.position_error_m.begin() + 100, pulled.position_error_m.begin() + 190), 1.0)
      << "the scene should be one that fools a re-anchoring without the travel and reach gates";
}

TEST(PoleParticleFilter, WithLandmarkUpdatesItStaysLocalizedButLooser) {
  const std::vector<MapLandmark> truth = Sidewalk();
  const LandmarkGrid map(truth);
  PoleParticleFilterConfig updating;
  updating.update_landmarks = true;
  const DriveResult loose = Drive(truth, map, Rigid2d(0.5, -0.4, 0.08), 61, updating);
  const DriveResult tight = Drive(truth, map, Rigid2d(0.5, -0.4, 0.08), 61);
  double loose_sum = 0, tight_sum = 0;
  for (size_t k = 100; k < loose.position_error_m.size(); ++k) {
    ASSERT_FALSE(loose.lost[k]) << "at " << k * 0.1 << " s";
    ASSERT_LT(loose.position_error_m[k], 0.5) << "at " << k * 0.1 << " s";
    loose_sum += loose.position_error_m[k];
    tight_sum += tight.position_error_m[k];
  }
  EXPECT_GT(loose_sum, tight_sum);
}

// The sidewalk's poles end at 20 m and the chair coasts on, its odometry's turn rate as good as
// the chair's (1 mrad/s), on the paper's filter without alignment: with the noise's mean taken
// out at each prediction the estimate follows the odometry; without, it random-walks by the noise over the
// root of the effective particles (as measured over ten seeds, the worst heading error while
// coasting is 12.8 mrad without on average, 3.3 mrad with).
TEST(PoleParticleFilter, MeanPreservingNoiseHoldsTheHeadingWhileCoasting) {
  std::vector<MapLandmark> truth;
  for (const MapLandmark& l : Sidewalk())
    if (l.mean.x() <= 20.0) truth.push_back(l);
  const LandmarkGrid map(truth);
  PoleParticleFilterConfig held;
  held.motion.a1 = 0.05;
  held.motion.a3 = 0.001;
  held.resample_kernel_h = 0.0;
  held.align_window_m = 0.0;
  PoleParticleFilterConfig walking = held;
  walking.mean_preserving_noise = false;
  double held_sum = 0.0, walking_sum = 0.0;
  for (uint64_t seed = 70; seed < 80; ++seed) {
    // From 26 s, when the last pole leaves the view, to the end at 40 s: the worst heading error.
    const DriveResult h = Drive(truth, map, Rigid2d(), seed, held, -1, Rigid2d(), nullptr, nullptr, 0.001);
    const DriveResult w = Drive(truth, map, Rigid2d(), seed, walking, -1, Rigid2d(), nullptr, nullptr, 0.001);
    held_sum += *std::max_element(h.heading_error_rad.begin() + 260, h.heading_error_rad.end());
    walking_sum += *std::max_element(w.heading_error_rad.begin() + 260, w.heading_error_rad.end());
  }
  std::printf("mean of the worst heading error while coasting: %.2f mrad held, %.2f mrad walking\n", held_sum * 100, walking_sum * 100);
  EXPECT_LT(held_sum, 0.5 * walking_sum);
}

TEST(PoleParticleFilter, TheSameSeedGivesTheSameEstimates) {
  const std::vector<MapLandmark> truth = Sidewalk();
  const LandmarkGrid map(truth);
  const DriveResult a = Drive(truth, map, Rigid2d(0.3, 0.2, 0.03), 64), b = Drive(truth, map, Rigid2d(0.3, 0.2, 0.03), 64);
  for (size_t k = 0; k < a.estimates.size(); ++k) {
    ASSERT_EQ(a.estimates[k].translation(), b.estimates[k].translation());
    ASSERT_EQ(a.estimates[k].rotation(), b.estimates[k].rotation());
  }
}

TEST(LandmarkGrid, FindsExactlyTheLandmarksWithinTheRadius) {
  const std::vector<MapLandmark> all = Sidewalk();
  const LandmarkGrid grid(all, 5.0);
  std::vector<int> found;
  grid.Query({30.0, 1.0}, 7.5, &found);
  std::vector<int> expected;
  for (size_t i = 0; i < all.size(); ++i)
    if ((all[i].mean.head<2>() - Eigen::Vector2d(30.0, 1.0)).norm() <= 7.5) expected.push_back(static_cast<int>(i));
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, expected);
  EXPECT_GE(expected.size(), 4u);
}


// Landmarks 1.5 m apart, all alike (an indoor arena's posts), ids 10..13; the robot at the origin.
std::vector<MapLandmark> Arena() {
  std::vector<MapLandmark> out;
  for (int i = 0; i < 4; ++i) {
    MapLandmark l;
    l.id = 10 + i;
    l.mean = Eigen::Vector3d(3.0, -2.25 + 1.5 * i, 0.0);
    l.covariance.setZero();
    out.push_back(l);
  }
  return out;
}

// Sightings whose ids the map does not have (another robot's barcode) are no landmarks: with ids
// the filter neither counts them nor lets them move the estimate, even where one lies exactly on
// a map landmark's spot; by geometry alone the same sighting is associated with that landmark.
TEST(PoleParticleFilter, IdAssociationIgnoresUnknownIds) {
  const LandmarkGrid map(Arena());
  const auto seen = [&](int i) { return PredictPole(Rigid2d(), map[static_cast<size_t>(i)].mean).z; };
  // Landmarks 10 and 11 where they are; "robot 3" seen 0.4 m beside landmark 12's spot, and
  // "robot 4" exactly on landmark 13's.
  const std::vector<PoleMeasurement> z = {seen(0), seen(1), PredictPole(Rigid2d(), {3.0, 0.35, 0.0}).z, seen(3)};
  const std::vector<int> ids = {10, 11, 3, 4};
  const auto run = [&](const std::vector<PoleMeasurement>& obs, const std::vector<int>& with_ids) {
    PoleParticleFilter filter(map, {}, RandomStream(5, "filter"));
    filter.Initialize(Rigid2d(), Eigen::Vector3d(0.04, 0.04, 0.001).asDiagonal());
    filter.Update(obs, Rigid2d(), with_ids);
    return std::pair{filter.MeanPose(), filter.health()};
  };
  const auto [with_unknown, health] = run(z, ids);
  const auto [known_only, known_health] = run({z[0], z[1]}, {10, 11});
  EXPECT_EQ(health.observations, 2) << "the two sightings of other robots are not observations of the map";
  EXPECT_EQ(health.associated, 2);
  EXPECT_NEAR((with_unknown.translation() - known_only.translation()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(with_unknown.rotation(), known_only.rotation(), 1e-12);
  const auto [by_geometry, geometry_health] = run(z, {});
  EXPECT_EQ(geometry_health.observations, 4);
  EXPECT_GE(geometry_health.associated, 3) << "by geometry the sighting on landmark 13's spot is landmark 13";
}

// A sighting's id names its landmark, where geometry would take the nearer one: the robot is 0.6 m
// off to the left of where it believes it is, so landmark 11 appears where the filter expects 12;
// by id the filter moves towards the truth, by geometry it stays put.
TEST(PoleParticleFilter, IdAssociationTakesTheNamedLandmark) {
  const LandmarkGrid map(Arena());
  const Rigid2d truth(0.0, 1.5, 0.0);  // believed at the origin
  std::vector<PoleMeasurement> z;
  for (int i = 0; i < 3; ++i) z.push_back(PredictPole(truth, map[static_cast<size_t>(i)].mean).z);
  const auto run = [&](const std::vector<int>& ids) {
    PoleParticleFilterConfig config;
    config.particles = 500;
    PoleParticleFilter filter(map, config, RandomStream(6, "filter"));
    filter.Initialize(Rigid2d(), Eigen::Vector3d(1.0, 1.0, 0.0001).asDiagonal());
    for (int k = 0; k < 3; ++k) filter.Update(z, Rigid2d(), ids);
    return filter.MeanPose();
  };
  EXPECT_LT((run({10, 11, 12}).translation() - truth.translation()).norm(), 0.2);
  EXPECT_GT((run({}).translation() - truth.translation()).norm(), 1.0) << "by geometry the sightings fit the wrong posts";
}

}  // namespace
}  // namespace sws::localization

namespace sws::localization {
namespace {

// A street whose poles stand in threes 0.7 m apart (a meter, a tree, a hydrant), one triple
// every 12 m on the right, and a mapped row on the left every 9 m; the first pole of each triple
// is not in the map (half the landmarks gone, as in Fig. 16). A particle one pole ahead explains
// the unmapped pole by the mapped one behind it.
TEST(PoleParticleFilter, AStartAmongUnmappedPolesDoesNotLockOnePoleAlong) {
  std::vector<MapLandmark> truth, mapped;
  int id = 0;
  for (double x = 4.0; x <= 150.0; x += 12.0)
    for (int k = 0; k < 3; ++k) {
      MapLandmark l;
      l.id = id++;
      l.mean = Eigen::Vector3d(x + 0.7 * k, -2.5, 0.10 + 0.01 * k);
      l.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal();
      truth.push_back(l);
      if (k > 0) mapped.push_back(l);
    }
  for (double x = 0.0; x <= 150.0; x += 9.0) {
    MapLandmark l;
    l.id = id++;
    l.mean = Eigen::Vector3d(x, 3.0, 0.2);
    l.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal();
    truth.push_back(l);
    mapped.push_back(l);
  }
  const LandmarkGrid map(mapped);
  // The hydrants, short, are found only from 2 s on.
  const Visibility hydrants_late = [&](int step, size_t index) { return step >= 20 || index >= 39 || index % 3 != 2; };
  // Runs of 20 seeds (a start 0.5 m and 0.1 rad uncertain) with the error above 0.5 m for 3 s.
  const auto failures = [&](const PoleParticleFilterConfig& config) {
    int failed = 0;
    for (uint64_t seed = 1; seed <= 20; ++seed) {
      const DriveResult run = Drive(truth, map, Rigid2d(), 100 + seed, config, -1, Rigid2d(), hydrants_late);
      int streak = 0, longest = 0;
      for (double e : run.position_error_m) longest = std::max(longest, streak = e > 0.5 ? streak + 1 : 0);
      failed += longest >= 30;
    }
    return failed;
  };
  PoleParticleFilterConfig stuck_only;  // re-anchoring only when nothing is associated
  stuck_only.recovery.ambiguity_after_updates = 0;
  EXPECT_GE(failures(stuck_only), 5) << "the scene should be one that locks a filter one pole along";
  const int failed = failures({});
  EXPECT_EQ(failed, 0);
}

}  // namespace
}  // namespace sws::localization
namespace sws::localization {
namespace {

// The chair's start (0.3 m, 0.05 rad about the true pose) beside a single mapped pole, seen for
// the first 8 m, then 32 m without one. A rotation about the pole explains its sightings, so the
// sightings leave the heading where the start put it; the lateral and heading errors at the end
// of the coast say how far the set's mean wandered along that rotation.
std::pair<double, double> StartBesideOnePole(const PoleParticleFilterConfig& config, uint64_t seed) {
  MapLandmark pole;
  pole.id = 0;
  pole.mean = Eigen::Vector3d(6.0, 2.0, 0.1);
  pole.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.01 * 0.01).asDiagonal();
  const LandmarkGrid map({pole});
  RandomStream world(seed, "world");
  PoleParticleFilter filter(map, config, RandomStream(seed, "filter"));
  filter.Initialize(Rigid2d(), Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.05 * 0.05).asDiagonal());
  Rigid2d pose;
  const double dt = 0.1;
  for (int k = 0; k < 400; ++k) {
    pose = DriveArc(pose, 1.0, 0.0, dt);
    filter.Predict(1.0 + world.Normal(0, 0.02), world.Normal(0, 0.002), dt);
    std::vector<PoleMeasurement> seen;
    const PredictedPole p = PredictPole(pose, pole.mean);
    if (p.z(0) <= 8.0 && std::abs(p.z(1)) <= 2.36)
      seen.push_back(p.z + PoleMeasurement(world.Normal(0, 0.03), world.Normal(0, 0.01), world.Normal(0, 0.01)));
    filter.Update(seen, Rigid2d());
  }
  const Rigid2d e = filter.MeanPose();
  return {std::abs(e.translation().y() - pose.translation().y()), std::abs(WrapAngle(e.rotation() - pose.rotation()))};
}

// Medians over 20 seeds of StartBesideOnePole's lateral and heading errors.
std::pair<double, double> MedianStartErrors(const PoleParticleFilterConfig& config) {
  std::vector<double> lateral, heading;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const auto [l, h] = StartBesideOnePole(config, seed);
    lateral.push_back(l);
    heading.push_back(h);
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return 0.5 * (v[9] + v[10]);
  };
  return {median(lateral), median(heading)};
}

TEST(PoleParticleFilter, TheChairsStartSetHoldsTheHeadingBesideOnePole) {
  // The chair's: a set of 600 until the heading is known (measured: medians 0.30 m, 7 mrad; with
  // 2000, 0.11 m and 3 mrad).
  const auto [lateral, heading] = MedianStartErrors(ChairFilterDefaults());
  EXPECT_LT(lateral, 0.45);
  EXPECT_LT(heading, 0.012);
  // The paper's 60 from the start wander along the rotation (measured: medians 0.68 m, 21 mrad;
  // 13 of 20 seeds over 0.5 m).
  PoleParticleFilterConfig sixty = ChairFilterDefaults();
  sixty.start_particles = 0;
  const auto [lateral_60, heading_60] = MedianStartErrors(sixty);
  EXPECT_GT(lateral_60, 0.5) << "the scene should be one where a small set drifts";
  EXPECT_GT(heading_60, 0.015);
}

}  // namespace
}  // namespace sws::localization

namespace sws::localization {
namespace {

// The chair's start (0.3 m, 0.05 rad about the true pose) on a curb where an unmapped pole
// stands 0.6 m before a mapped one and hides it for the first metre it is in view (from 8 m;
// the chair drives 3 m before that); a second mapped pole 12 m on tells the two explanations
// apart (tuning world 3 at half the landmarks). Returns how many of 20 seeds had the error above
// 0.5 m for 3 s. Measured: every landmark's log-likelihood counted in full, 20; at exponent 0.5,
// 12; 0.3 and 0.2, none (hidden for 1.5 m: 13 and 1).
int FailuresBehindAnUnmappedPole(const PoleParticleFilterConfig& config) {
  const double offset = 3.0;  // m driven before the first pole is within 8 m
  const auto pole = [](int id, double x, double y, double radius) {
    MapLandmark l;
    l.id = id;
    l.mean = Eigen::Vector3d(x, y, radius);
    l.covariance = Eigen::Vector3d(0.05 * 0.05, 0.05 * 0.05, 0.03 * 0.03).asDiagonal();
    return l;
  };
  const MapLandmark unmapped = pole(0, offset + 7.4, -2.5, 0.09);
  std::vector<MapLandmark> mapped = {pole(1, offset + 8.0, -2.5, 0.14), pole(2, offset + 20.0, -2.5, 0.2)};
  for (int k = 0; k < 6; ++k) mapped.push_back(pole(3 + k, 30.0 + 6.0 * k, k % 2 ? 2.5 : -2.5, 0.1));
  std::vector<MapLandmark> truth = mapped;
  truth.push_back(unmapped);
  const LandmarkGrid map(mapped);
  int failed = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    RandomStream world(seed, "world");
    PoleParticleFilter filter(map, config, RandomStream(seed, "filter"));
    filter.Initialize(Rigid2d(), Eigen::Vector3d(0.3 * 0.3, 0.3 * 0.3, 0.05 * 0.05).asDiagonal());
    Rigid2d pose;
    const double dt = 0.2;  // the nodding lidar's sweeps
    int streak = 0, longest = 0;
    for (int k = 0; k < 300; ++k) {
      pose = DriveArc(pose, 1.0, 0.0, dt);
      filter.Predict(1.0 + world.Normal(0, 0.02), world.Normal(0, 0.002), dt);
      std::vector<PoleMeasurement> seen;
      for (const MapLandmark& l : truth) {
        const PredictedPole p = PredictPole(pose, l.mean);
        if (p.z(0) > 8.0 || std::abs(p.z(1)) > 2.36) continue;
        if (l.id == 1 && pose.translation().x() < offset + 1.0) continue;  // behind the unmapped one
        seen.push_back(p.z + PoleMeasurement(world.Normal(0, 0.03), world.Normal(0, 0.01), world.Normal(0, 0.02)));
      }
      filter.Update(seen, Rigid2d());
      const double error = (filter.MeanPose().translation() - pose.translation()).norm();
      longest = std::max(longest, streak = error > 0.5 ? streak + 1 : 0);
    }
    failed += longest >= 15;
  }
  return failed;
}

TEST(PoleParticleFilter, TheChairsStartHoldsBothExplanationsOfAPoleHiddenBehindAnUnmappedOne) {
  EXPECT_EQ(FailuresBehindAnUnmappedPole(ChairFilterDefaults()), 0);
  // Each sweep's sightings counted in full: the set commits to the first explanation.
  PoleParticleFilterConfig untempered = ChairFilterDefaults();
  untempered.likelihood_exponent = 1.0;
  EXPECT_GE(FailuresBehindAnUnmappedPole(untempered), 15) << "the scene should be one that locks the chair one pole along";
}

}  // namespace
}  // namespace sws::localization
