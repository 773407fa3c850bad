#include "scenarios/record_run.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>

#include "stack/common/error.h"
#include "stack/io/swslog_reader.h"
#include "stack/msgs/pose.h"
#include "worlds/world_generator.h"

namespace sws::scenarios {
namespace {

struct Recorded {
  std::vector<Eigen::Vector2d> poles;  // of the world the log's spec regenerates
  std::string world_seed;              // the log's metadata
  Eigen::Vector2d end_xy;              // the true end of the drive
};

Recorded Record(std::optional<uint64_t> world_seed, uint64_t run_seed) {
  RecordOptions o;
  o.world_file = worlds::WorldSpecPath("tiny");
  o.robot = "wheelchair";
  o.route = "1:2";
  o.sensors_off = {"tof_left", "tof_right"};
  o.world_seed = world_seed;
  o.seed = run_seed;
  o.out = std::filesystem::temp_directory_path() /
          ("sws_record_run_test_" + std::to_string(world_seed.value_or(0)) + "_" + std::to_string(run_seed) + ".swslog");
  RecordRun(o);
  const io::LogReader log(o.out);
  Recorded r;
  r.world_seed = log.Metadata("world_seed").value_or("");
  const worlds::World world = worlds::GenerateWorld(worlds::ParseWorldSpec(*log.Metadata("world_spec"), "world_spec"),
                                                    std::stoull(r.world_seed));
  for (const worlds::Pole& p : world.poles) r.poles.push_back(p.position);
  r.end_xy = log.Read<msgs::PoseStamped>("ground_truth").back().parent_from_child.translation().head<2>();
  std::filesystem::remove(o.out);
  return r;
}

// The world seed picks the world; the run seed (sensor noise, the driver) does not.
TEST(RecordRun, TheWorldSeedChangesTheWorldAndTheRunSeedDoesNot) {
  const Recorded a = Record(std::nullopt, 5), b = Record(std::nullopt, 6), c = Record(7, 5);
  EXPECT_EQ(a.world_seed, "1");  // tiny.yaml's own
  EXPECT_EQ(b.world_seed, "1");
  EXPECT_EQ(c.world_seed, "7");
  ASSERT_EQ(a.poles.size(), b.poles.size());
  for (size_t i = 0; i < a.poles.size(); ++i) EXPECT_EQ(a.poles[i], b.poles[i]) << "pole " << i;
  // The run seed moves the drive a little, not the world.
  EXPECT_LT((a.end_xy - b.end_xy).norm(), 2.0);
  EXPECT_GT((a.end_xy - b.end_xy).norm(), 0.0);
  // Another world seed, another world: its poles stand elsewhere.
  size_t moved = 0;
  for (size_t i = 0; i < std::min(a.poles.size(), c.poles.size()); ++i) moved += (a.poles[i] - c.poles[i]).norm() > 0.1;
  EXPECT_TRUE(a.poles.size() != c.poles.size() || moved > a.poles.size() / 2) << moved << " of " << a.poles.size() << " moved";
}

// A drive that does not finish is an error saying so, leaves no log at the asked-for path, and
// keeps what it recorded as a complete log beside it: over time, or stalled.
TEST(RecordRun, ADriveThatDoesNotFinishKeepsWhatItRecordedUnderAnotherName) {
  for (const bool stall : {false, true}) {
    RecordOptions o;
    o.world_file = worlds::WorldSpecPath("tiny");
    o.robot = "wheelchair";
    o.route = "1:2";
    o.sensors_off = {"tof_left", "tof_right"};
    o.seed = 3;
    // From a standstill the chair needs longer than 0.3 s for its first 5 m.
    (stall ? o.max_stall_s : o.max_sim_s) = stall ? 0.3 : 2.0;
    o.out = std::filesystem::temp_directory_path() / fmt::format("sws_record_run_unfinished_{}.swslog", stall);
    const std::filesystem::path kept = UnfinishedLogPath(o.out);
    EXPECT_EQ(kept.filename().string(), fmt::format("sws_record_run_unfinished_{}.unfinished.swslog", stall));
    std::filesystem::remove(kept);
    try {
      RecordRun(o);
      ADD_FAILURE() << "the drive finished";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(stall ? "made less than 5 m of progress in 0.3 s" : "did not finish within 2 s"), std::string::npos) << what;
      EXPECT_NE(what.find(kept.string()), std::string::npos) << what;
      EXPECT_NE(what.find("world seed 1, run seed 3"), std::string::npos) << what;
    }
    EXPECT_FALSE(std::filesystem::exists(o.out));
    ASSERT_TRUE(std::filesystem::exists(kept));
    const io::LogReader log(kept);
    EXPECT_NE(log.Metadata("unfinished").value_or("").find("the drive"), std::string::npos);
    const auto truth = log.Read<msgs::PoseStamped>("ground_truth");
    ASSERT_FALSE(truth.empty());
    const double end_s = truth.back().stamp.seconds();
    EXPECT_GT(end_s, stall ? 0.25 : 1.9);
    EXPECT_LT(end_s, stall ? 1.0 : 2.2);
    std::filesystem::remove(kept);
  }
}

}  // namespace
}  // namespace sws::scenarios
