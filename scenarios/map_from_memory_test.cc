// The mapping pipeline reads a Recording, not a file: a trike lap held in memory gives the map its
// log gives.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenarios/record_run.h"
#include "stack/common/map_frame.h"
#include "stack/io/output_files.h"
#include "stack/io/swslog_reader.h"
#include "stack/mapping/anchors_file.h"
#include "stack/mapping/map_builder.h"
#include "worlds/world_files.h"
#include "worlds/world_generator.h"

namespace sws::scenarios {
namespace {

TEST(BuildMap, ATrikeLapHeldInMemoryGivesTheMapItsLogGives) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "sws_map_from_memory_test";
  std::filesystem::create_directories(dir);
  RecordOptions o;
  o.world_file = worlds::WorldSpecPath("tiny");
  o.robot = "trike";
  o.seed = 2;
  o.out = dir / "trike.swslog";
  RecordRun(o);
  const worlds::World world = worlds::LoadAndGenerateWorld(o.world_file);
  io::WriteFileAtomically(dir / "anchors.yaml", worlds::AnchorsYaml(world));
  const auto anchors = mapping::LoadAnchors(dir / "anchors.yaml", MapFrame(world.spec.origin)).anchors;

  const io::LogReader log(o.out);
  const io::MemoryRecording memory = io::CopyToMemory(log);
  const mapping::MapBuildResult from_log = mapping::BuildMap(log, {}, anchors);
  const mapping::MapBuildResult from_memory = mapping::BuildMap(memory, {}, anchors);
  ASSERT_GT(from_log.v2.size(), 5u);
  ASSERT_EQ(from_memory.v2.size(), from_log.v2.size());
  for (size_t k = 0; k < from_log.v2.size(); ++k) {
    EXPECT_EQ(from_memory.v2[k].position_m, from_log.v2[k].position_m) << "landmark " << k;
    EXPECT_EQ(from_memory.v2[k].signature_m, from_log.v2[k].signature_m) << "landmark " << k;
  }
  EXPECT_EQ(from_memory.route.nodes.size(), from_log.route.nodes.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sws::scenarios
