#include "sim/plot/image.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

namespace fs = std::filesystem;

// A fresh empty folder for one test.
fs::path TestFolder(const std::string& name) {
  const fs::path folder = fs::path(::testing::TempDir()) / ("sim_render_image_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

Image Gradient(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(static_cast<size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      uint8_t* p = image.rgb.data() + (static_cast<size_t>(row) * width + col) * 3;
      p[0] = static_cast<uint8_t>(col * 255 / (width - 1));
      p[1] = static_cast<uint8_t>(row * 255 / (height - 1));
      p[2] = static_cast<uint8_t>((col * 7 + row * 13) % 256);
    }
  }
  return image;
}

TEST(ImageTest, WritePngThenReadPngRoundTripsByteIdentically) {
  const fs::path file = TestFolder("roundtrip") / "gradient.png";
  const Image image = Gradient(37, 23);
  WritePng(image, file);
  const Image back = ReadPng(file);
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(ImageTest, PixelIndexesRowsFromTheTop) {
  const Image image = Gradient(10, 5);
  EXPECT_EQ(image.Pixel(0, 0)[1], 0);  // green encodes the row
  EXPECT_EQ(image.Pixel(0, 4)[1], 255);
  EXPECT_EQ(image.Pixel(9, 0)[0], 255);  // red encodes the column
}

TEST(ImageTest, WritePngLeavesNoTemporaryFileAndReplacesAnOldFile) {
  const fs::path folder = TestFolder("replace");
  const fs::path file = folder / "out.png";
  WritePng(Gradient(8, 8), file);
  WritePng(Gradient(16, 4), file);
  EXPECT_EQ(ReadPng(file).width, 16);
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(folder)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(ImageTest, WritePngIntoMissingFolderThrowsInputErrorNamingThePathAndWritesNothing) {
  const fs::path folder = TestFolder("missing") / "no_such_folder";
  const fs::path file = folder / "out.png";
  try {
    WritePng(Gradient(4, 4), file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_FALSE(fs::exists(folder));
}

TEST(ImageTest, WritePngIntoUnwritableFolderThrowsInputError) {
  // /proc refuses new files even to root, so this holds however the tests are run.
  const fs::path file = "/proc/sws_image_test.png";
  try {
    WritePng(Gradient(4, 4), file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
}

TEST(ImageTest, ReadPngOfMissingOrCorruptFileThrowsInputError) {
  const fs::path folder = TestFolder("corrupt");
  EXPECT_THROW(ReadPng(folder / "absent.png"), InputError);
  const fs::path junk = folder / "junk.png";
  std::ofstream(junk) << "not a png";
  try {
    ReadPng(junk);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(junk.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sws::sim
