#include "sim/plot/box_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "sim/plot/bitmap_font.h"

namespace sws::sim {
namespace {

namespace fs = std::filesystem;

constexpr Rgb kBoxBlue{166, 206, 227};  // RenderBoxPlot's box fill
constexpr Rgb kBlack{0, 0, 0};

Image WhiteImage(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(static_cast<size_t>(width) * height * 3, 255);
  return image;
}

bool IsColour(const Image& image, int col, int row, const Rgb& colour) {
  const uint8_t* p = image.Pixel(col, row);
  return p[0] == colour[0] && p[1] == colour[1] && p[2] == colour[2];
}

bool IsDark(const Image& image, int col, int row) {
  const uint8_t* p = image.Pixel(col, row);
  return p[0] < 128 && p[1] < 128 && p[2] < 128;
}

int CountDark(const Image& image) {
  int dark = 0;
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) dark += IsDark(image, col, row);
  }
  return dark;
}

// First and last rows of column `col` with the box fill colour; {-1, -1} when there are none.
std::pair<int, int> BoxRows(const Image& image, int col) {
  std::pair<int, int> rows{-1, -1};
  for (int row = 0; row < image.height; ++row) {
    if (!IsColour(image, col, row, kBoxBlue)) continue;
    if (rows.first < 0) rows.first = row;
    rows.second = row;
  }
  return rows;
}

// Mean row of the dark (median line) pixels inside the box in column `col`.
double MedianRow(const Image& image, int col) {
  const auto [first, last] = BoxRows(image, col);
  double sum = 0.0;
  int count = 0;
  for (int row = first; row <= last; ++row) {
    if (IsDark(image, col, row)) {
      sum += row;
      ++count;
    }
  }
  return count > 0 ? sum / count : -1.0;
}

// The row RenderBoxPlot should put `value` on, from the plot frame and the axis range.
double ExpectedRow(const BoxPlotLayout& layout, double value) {
  return layout.plot_bottom - (value - layout.y_min) / (layout.y_max - layout.y_min) *
                                  (layout.plot_bottom - layout.plot_top);
}

TEST(BoxStatsTest, OutlierBeyondOneAndAHalfIqrLeavesTheWhiskers) {
  const BoxStats stats = ComputeBoxStats({9, 1, 2, 3, 100, 4, 5, 6, 7, 8});
  EXPECT_DOUBLE_EQ(stats.q1, 3.25);
  EXPECT_DOUBLE_EQ(stats.median, 5.5);
  EXPECT_DOUBLE_EQ(stats.q3, 7.75);
  EXPECT_DOUBLE_EQ(stats.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(stats.whisker_high, 9.0);
  EXPECT_EQ(stats.outliers, std::vector<double>{100.0});
}

TEST(BoxStatsTest, QuartilesInterpolateLikeNumpyForOddAndEvenCounts) {
  const BoxStats odd = ComputeBoxStats({5, 3, 1, 4, 2});
  EXPECT_DOUBLE_EQ(odd.q1, 2.0);
  EXPECT_DOUBLE_EQ(odd.median, 3.0);
  EXPECT_DOUBLE_EQ(odd.q3, 4.0);
  const BoxStats even = ComputeBoxStats({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(even.q1, 1.75);
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_DOUBLE_EQ(even.q3, 3.25);
  EXPECT_TRUE(even.outliers.empty());
  const BoxStats single = ComputeBoxStats({7});
  EXPECT_DOUBLE_EQ(single.whisker_low, 7.0);
  EXPECT_DOUBLE_EQ(single.whisker_high, 7.0);
}

TEST(BoxStatsTest, WhiskerNeverReachesIntoTheBox) {
  // 0 is an outlier and the next value, 10, lies inside the box: the whisker stops at q1.
  const BoxStats stats = ComputeBoxStats({0, 10, 10.1, 10.2});
  EXPECT_DOUBLE_EQ(stats.whisker_low, stats.q1);
  EXPECT_EQ(stats.outliers, std::vector<double>{0.0});
}

TEST(BoxPlotTest, BoxesSpanTheirQuartilesAndMediansOrderTheLines) {
  const std::vector<BoxPlotSeries> series = {{"low", {1, 2, 3, 4, 5, 6, 7, 8, 9}, {}},
                                             {"high", {4, 5, 6, 7, 8, 9, 9.5}, {}}};
  BoxPlotStyle style;
  style.title = "test";
  style.y_label = "value";
  style.y_min = 0.0;
  style.y_max = 10.0;
  const Image image = RenderBoxPlot(series, style);
  ASSERT_EQ(image.width, style.width);
  ASSERT_EQ(image.height, style.height);
  ASSERT_EQ(image.rgb.size(), static_cast<size_t>(image.width) * image.height * 3);

  const BoxPlotLayout layout = ComputeBoxPlotLayout(series, style);
  EXPECT_EQ(layout.y_min, 0.0);
  EXPECT_EQ(layout.y_max, 10.0);
  for (size_t i = 0; i < series.size(); ++i) {
    const BoxStats stats = ComputeBoxStats(series[i].values);
    const auto [first, last] = BoxRows(image, layout.box_centres[i]);
    EXPECT_NEAR(first, ExpectedRow(layout, stats.q3), 2.0) << series[i].label;
    EXPECT_NEAR(last, ExpectedRow(layout, stats.q1), 2.0) << series[i].label;
  }
  const double low_median = MedianRow(image, layout.box_centres[0]);
  const double high_median = MedianRow(image, layout.box_centres[1]);
  EXPECT_NEAR(low_median, ExpectedRow(layout, 5.0), 2.0);
  EXPECT_LT(high_median, low_median);
}

TEST(BoxPlotTest, EmptySeriesGetsALabelButNoBox) {
  const std::vector<BoxPlotSeries> series = {{"full", {1, 2, 3}, {}}, {"empty", {}, {}}};
  const BoxPlotStyle style;
  const Image image = RenderBoxPlot(series, style);
  const BoxPlotLayout layout = ComputeBoxPlotLayout(series, style);
  EXPECT_GE(BoxRows(image, layout.box_centres[0]).first, 0);
  EXPECT_EQ(BoxRows(image, layout.box_centres[1]).first, -1);
  bool label_drawn = false;
  for (int row = layout.plot_bottom + 2; row < image.height; ++row) {
    for (int col = layout.box_centres[1] - 20; col <= layout.box_centres[1] + 20; ++col) {
      label_drawn = label_drawn || IsDark(image, col, row);
    }
  }
  EXPECT_TRUE(label_drawn);
}

TEST(BoxPlotTest, AutomaticAxisStartsAtZeroAndEndsOnANiceTickAboveAllData) {
  const std::vector<BoxPlotSeries> series = {{"a", {0.02, 0.05, 0.37}, {}}, {"b", {0.1}, 0.41}};
  const BoxPlotLayout layout = ComputeBoxPlotLayout(series, BoxPlotStyle{});
  EXPECT_EQ(layout.y_min, 0.0);
  EXPECT_GE(layout.y_max, 0.41);
  EXPECT_LE(layout.y_max, 0.5 + 1e-12);
  EXPECT_GE(layout.y_ticks.size(), 5u);
  EXPECT_LE(layout.y_ticks.size(), 8u);
  const double mantissa = layout.y_step / std::pow(10.0, std::floor(std::log10(layout.y_step)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
              std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
      << mantissa;
  EXPECT_NEAR(layout.y_ticks.front(), 0.0, 1e-12);
  EXPECT_NEAR(layout.y_ticks.back(), layout.y_max, 1e-12);
}

TEST(BoxPlotTest, BadInputThrowsInvalidArgumentNamingTheProblem) {
  const std::vector<BoxPlotSeries> one = {{"a", {1, 2}, {}}};
  auto message_of = [](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no exception";
  };
  EXPECT_NE(message_of([] { RenderBoxPlot({}, BoxPlotStyle{}); }).find("no series"),
            std::string::npos);
  BoxPlotStyle small;
  small.width = 199;
  EXPECT_NE(message_of([&] { RenderBoxPlot(one, small); }).find("below the minimum"),
            std::string::npos);
  small.width = 200;
  small.height = 149;
  EXPECT_NE(message_of([&] { RenderBoxPlot(one, small); }).find("below the minimum"),
            std::string::npos);
  BoxPlotStyle inverted;
  inverted.y_min = 2.0;
  inverted.y_max = 1.0;
  EXPECT_NE(message_of([&] { RenderBoxPlot(one, inverted); }).find("not below y_max"),
            std::string::npos);
  const std::vector<BoxPlotSeries> nan = {{"bad", {1, std::nan("")}, {}}};
  EXPECT_NE(message_of([&] { RenderBoxPlot(nan, BoxPlotStyle{}); }).find("\"bad\""),
            std::string::npos);
  EXPECT_THROW(ComputeBoxStats({}), std::invalid_argument);
}

TEST(BoxPlotTest, WriteBoxPlotPngWritesAnImageOfTheRequestedSize) {
  const fs::path file = fs::temp_directory_path() / "sim_box_plot_test_size.png";
  BoxPlotStyle style;
  style.width = 320;
  style.height = 200;
  WriteBoxPlotPng({{"a", {1, 2, 3, 4}, 2.5}}, style, file);
  const Image back = ReadPng(file);
  EXPECT_EQ(back.width, 320);
  EXPECT_EQ(back.height, 200);
  fs::remove(file);
}

// Not a check: writes a sample picture to look at, <temp>/box_plot_demo.png.
TEST(BoxPlotTest, WritesDemoPicture) {
  std::mt19937 random(7);
  std::vector<BoxPlotSeries> series;
  const std::vector<std::pair<std::string, double>> groups = {
      {"100 %", 0.04}, {"75 %", 0.05}, {"50 %", 0.07}, {"25 %", 0.1}};
  const std::vector<double> references = {0.05, 0.06, 0.08, 0.12};
  for (size_t g = 0; g < groups.size(); ++g) {
    std::normal_distribution<double> error(0.0, groups[g].second);
    BoxPlotSeries s{groups[g].first, {}, references[g]};
    for (int i = 0; i < 30; ++i) s.values.push_back(std::abs(error(random)));
    series.push_back(s);
  }
  BoxPlotStyle style;
  style.title = "1D localization error at 30 reference landmarks";
  style.y_label = "1D error (m)";
  const fs::path file = fs::temp_directory_path() / "box_plot_demo.png";
  WriteBoxPlotPng(series, style, file);
  EXPECT_TRUE(fs::exists(file));
}

TEST(BitmapFontTest, DrawsInkForLettersAndNoneForSpaceInsideTheTextBox) {
  Image image = WhiteImage(40, 30);
  DrawText(image, 0, 0, " ", kBlack, 2);
  EXPECT_EQ(CountDark(image), 0);
  DrawText(image, 3, 4, "A", kBlack, 2);
  EXPECT_GT(CountDark(image), 20);
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const bool inside =
          col >= 3 && col < 3 + TextWidth("A", 2) && row >= 4 && row < 4 + TextHeight(2);
      if (!inside) {
        EXPECT_FALSE(IsDark(image, col, row)) << col << "," << row;
      }
    }
  }
  EXPECT_EQ(TextWidth("", 2), 0);
  EXPECT_EQ(TextWidth("ab", 3), (kGlyphAdvance + kGlyphWidth) * 3);
  EXPECT_EQ(TextWidth("\xC3\xA9", 1), kGlyphWidth);  // one UTF-8 character, one '?'
}

TEST(BitmapFontTest, ClipsAtTheImageEdgesWithoutWrappingOrWritingPastTheEnd) {
  Image image = WhiteImage(30, 20);
  const size_t pixel_bytes = image.rgb.size();
  image.rgb.resize(pixel_bytes + 64, 7);  // sentinel bytes just past the last pixel
  DrawText(image, image.width - 3, 2, "MW", kBlack, 2);
  DrawText(image, image.width - 3, image.height - 3, "MW", kBlack, 3);
  DrawText(image, -4, -6, "MW", kBlack, 2);
  DrawTextRotatedCcw(image, image.width - 2, image.height - 2, "MW", kBlack, 2);
  EXPECT_TRUE(IsDark(image, image.width - 3, 2));  // M's left stroke
  for (size_t i = pixel_bytes; i < image.rgb.size(); ++i) ASSERT_EQ(image.rgb[i], 7);
  for (int row = 3; row < 16; ++row) {  // a wrap would show at the left of the next rows
    EXPECT_FALSE(IsDark(image, 0, row)) << row;
  }
}

TEST(BitmapFontTest, RotatedTextReadsBottomToTop) {
  Image image = WhiteImage(40, 40);
  const int scale = 2;
  DrawTextRotatedCcw(image, 5, 6, "L", kBlack, scale);
  const int box_width = TextHeight(scale);
  const int box_height = TextWidth("L", scale);
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      const bool inside = col >= 5 && col < 5 + box_width && row >= 6 && row < 6 + box_height;
      if (!inside) {
        EXPECT_FALSE(IsDark(image, col, row)) << col << "," << row;
      }
    }
  }
  // The L's stem lies along the bottom edge, its top to the left; its foot rises at the right.
  EXPECT_TRUE(IsDark(image, 5, 6 + box_height - 1));
  EXPECT_FALSE(IsDark(image, 5, 6));
  EXPECT_TRUE(IsDark(image, 5 + (kCapHeight - 1) * scale, 6));
}

}  // namespace
}  // namespace sws::sim
