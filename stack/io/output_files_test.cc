#include "stack/io/output_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "stack/common/error.h"

namespace sws::io {
namespace fs = std::filesystem;

namespace {

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path TempDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sws_output_files_test_" + name);
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(OutputDirectory, FilesAppearOnlyOnCommit) {
  const fs::path dir = TempDir("commit");
  {
    OutputDirectory out(dir);
    out.Add("a.txt", "alpha");
    out.Add("b.txt", "beta");
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "a.txt"), "alpha");
  EXPECT_EQ(Read(dir / "b.txt"), "beta");
  int entries = 0;
  for (auto& e : fs::directory_iterator(dir)) entries += e.exists();
  EXPECT_EQ(entries, 2) << "no staging folder left behind";
}

TEST(OutputDirectory, AbandonedOutputLeavesNothing) {
  // A folder it made goes again; a folder that was there stays, as it was.
  const fs::path made = TempDir("abandon");
  ASSERT_FALSE(fs::exists(made));
  {
    OutputDirectory out(made);
    out.Add("a.txt", "alpha");
  }
  EXPECT_FALSE(fs::exists(made));
  const fs::path there = TempDir("abandon_existing");
  fs::create_directories(there);
  {
    OutputDirectory out(there);
    out.Add("a.txt", "alpha");
  }
  EXPECT_TRUE(fs::is_directory(there));
  EXPECT_TRUE(fs::is_empty(there));
}

// A file staged for another library that never wrote it (a drive that failed) stops the commit
// before anything moves; discarded, it is not asked for.
TEST(OutputDirectory, AStagedFileNeverWrittenStopsTheCommitUnlessDiscarded) {
  const fs::path dir = TempDir("unwritten");
  {
    OutputDirectory out(dir);
    out.Add("a.txt", "alpha");
    out.StagePath("w/trike.swslog");
    try {
      out.Commit();
      ADD_FAILURE() << "committed without the staged file";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("trike.swslog: staged but never written"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir / "a.txt"));
  }
  EXPECT_FALSE(fs::exists(dir));
  {
    OutputDirectory out(dir);
    out.Add("a.txt", "alpha");
    std::ofstream(out.StagePath("w/trike.swslog")) << "half a lap";
    out.Discard("w/trike.swslog");
    out.Commit();
  }
  EXPECT_EQ(Read(dir / "a.txt"), "alpha");
  EXPECT_FALSE(fs::exists(dir / "w" / "trike.swslog"));
}

TEST(OutputDirectory, UnwritableFolderIsAnInputError) {
  EXPECT_THROW(OutputDirectory("/proc/sws_cannot_create_here"), InputError);
  const fs::path file = TempDir("file_in_the_way");
  std::ofstream(file) << "x";
  EXPECT_THROW(OutputDirectory{file}, InputError);
}

TEST(WriteFileAtomically, ReplacesAndRejectsMissingFolder) {
  const fs::path dir = TempDir("atomic");
  fs::create_directories(dir);
  WriteFileAtomically(dir / "x.json", "1");
  WriteFileAtomically(dir / "x.json", "2");
  EXPECT_EQ(Read(dir / "x.json"), "2");
  EXPECT_THROW(WriteFileAtomically(dir / "missing" / "x.json", "3"), InputError);
}

}  // namespace sws::io
