#include "scenarios/range_bearing_calibration.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sim/range_bearing/arena_dataset.h"
#include "stack/common/error.h"
#include "stack/io/import/range_bearing.h"

namespace sws::scenarios {
namespace {

namespace fs = std::filesystem;

// A synthetic arena run (600 s, the robot answering its commands at once, so that its odometry
// errors are the scales and the white noise a1..a4 describe) written as files, imported, and
// calibrated from its truth.
struct Calibrated {
  sim::ArenaDataset dataset;
  CalibrationResult fit;
};

Calibrated CalibrateArena(uint64_t seed, int robot) {
  sim::ArenaDatasetSpec spec;
  spec.seed = seed;
  spec.robot = robot;
  spec.duration_s = 600.0;
  spec.response_time_s = 0.0;  // white noise only: what a1..a4 describe
  Calibrated c{sim::GenerateArenaDataset(spec), {}};
  const fs::path dir = fs::temp_directory_path() / ("sws_calibration_test_" + std::to_string(getpid()) + "_" + std::to_string(seed));
  sim::WriteArenaDataset(c.dataset, dir);
  io::import::RangeBearingFiles files{dir / "odometry.txt", dir / "observations.txt", dir / "landmarks.txt",
                                      dir / "groundtruth.txt", std::nullopt, ""};
  io::import::ImportRangeBearing(files, dir / "run.swslog");
  CalibrationOptions o;
  o.log_file = dir / "run.swslog";
  c.fit = CalibrateRangeBearing(o);
  fs::remove_all(dir);
  return c;
}

// Calibration recovers the synthetic run's noise within 20 % (range and bearing sigma; the
// odometry's a1, a2, a4, the three it has), its odometry scales within 1 %, its range limits and
// field of view within 10 %; and a3, which the run does not have, comes out too small to matter:
// at driving speed it adds less than a fifth of what a4 adds while turning.
TEST(RangeBearingCalibration, RecoversTheNoiseOfASyntheticRun) {
  for (const auto& [seed, robot] : {std::pair{uint64_t{1}, 1}, std::pair{uint64_t{2}, 4}}) {
    SCOPED_TRACE(testing::Message() << "dataset seed " << seed << " robot " << robot);
    const Calibrated c = CalibrateArena(seed, robot);
    const localization::RangeBearingRobot& truth = c.dataset.robot;
    const localization::RangeBearingRobot& fit = c.fit.robot;
    const auto within = [](double fitted, double expected, double share) { return std::abs(fitted / expected - 1.0) <= share; };
    EXPECT_PRED3(within, fit.sensor.range_sigma_m, truth.sensor.range_sigma_m, 0.2);
    EXPECT_PRED3(within, fit.sensor.bearing_sigma_rad, truth.sensor.bearing_sigma_rad, 0.2);
    EXPECT_PRED3(within, fit.odometry.noise.a1, truth.odometry.noise.a1, 0.2);
    EXPECT_PRED3(within, fit.odometry.noise.a2, truth.odometry.noise.a2, 0.2);
    EXPECT_PRED3(within, fit.odometry.noise.a4, truth.odometry.noise.a4, 0.2);
    EXPECT_LT(fit.odometry.noise.a3 * 0.15 * 0.15, 0.2 * truth.odometry.noise.a4 * 0.4 * 0.4);
    EXPECT_PRED3(within, fit.odometry.v_scale, truth.odometry.v_scale, 0.01);
    EXPECT_PRED3(within, fit.odometry.w_scale, truth.odometry.w_scale, 0.01);
    EXPECT_NEAR(fit.odometry.w_bias_radps, 0.0, 0.002);
    EXPECT_NEAR(fit.sensor.mount_yaw_rad, 0.0, 0.01);
    EXPECT_PRED3(within, fit.sensor.max_range_m, truth.sensor.max_range_m, 0.1);
    EXPECT_PRED3(within, fit.sensor.min_range_m, truth.sensor.min_range_m, 0.1);
    EXPECT_PRED3(within, fit.sensor.field_of_view_rad, truth.sensor.field_of_view_rad, 0.1);
    EXPECT_GT(c.fit.report["sensor"]["of_other_ids"].get<int>(), 0) << "the other robots were seen, and set aside";
  }
}

TEST(RangeBearingCalibration, ALogWithoutGroundTruthIsAnError) {
  sim::ArenaDatasetSpec spec;
  spec.duration_s = 60.0;
  const fs::path dir = fs::temp_directory_path() / ("sws_calibration_test_nogt_" + std::to_string(getpid()));
  sim::WriteArenaDataset(sim::GenerateArenaDataset(spec), dir);
  io::import::ImportRangeBearing({dir / "odometry.txt", dir / "observations.txt", dir / "landmarks.txt", std::nullopt, std::nullopt, ""},
                                 dir / "run.swslog");
  CalibrationOptions o;
  o.log_file = dir / "run.swslog";
  try {
    CalibrateRangeBearing(o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no 'ground_truth' stream"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sws::scenarios
