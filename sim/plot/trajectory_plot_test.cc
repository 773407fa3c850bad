#include "sim/plot/trajectory_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>

namespace sws::sim {
namespace {

bool Is(const Image& image, int col, int row, const Rgb& color) {
  const uint8_t* p = image.Pixel(col, row);
  return p[0] == color[0] && p[1] == color[1] && p[2] == color[2];
}

// The first and last column of `color` on `row`, and the first and last row of it on `col`
// (-1 when absent).
std::pair<int, int> ColumnsOn(const Image& image, int row, const Rgb& color) {
  int first = -1, last = -1;
  for (int c = 0; c < image.width; ++c)
    if (Is(image, c, row, color)) last = c, first = first < 0 ? c : first;
  return {first, last};
}
std::pair<int, int> RowsOn(const Image& image, int col, const Rgb& color) {
  int first = -1, last = -1;
  for (int r = 0; r < image.height; ++r)
    if (Is(image, col, r, color)) last = r, first = first < 0 ? r : first;
  return {first, last};
}

TEST(TrajectoryPlot, ARectangleKeepsItsAspectOnAPictureOfAnotherShape) {
  // A 40 x 10 m rectangle and a cross through its middle on a 1000 x 500 picture: the box is
  // drawn 4 times as wide as tall (the legend sits in a corner, off the cross).
  const Rgb blue{31, 119, 180}, green{44, 160, 44};
  const PlotTrack box{"box", {{0, 0}, {40, 0}, {40, 10}, {0, 10}, {0, 0}}, blue, false};
  const PlotTrack cross{"cross", {{0, 5}, {40, 5}, {20, 5}, {20, 0}, {20, 10}}, green, false};
  const Image image = RenderTrajectoryPlot({box, cross}, {"a box", 1000, 500});
  const auto [r0, r1] = RowsOn(image, (ColumnsOn(image, 250, green).first + ColumnsOn(image, 250, green).second) / 2, green);
  ASSERT_GT(r1, r0);
  const auto [c0, c1] = ColumnsOn(image, (r0 + r1) / 2, green);
  ASSERT_GT(c1, c0);
  EXPECT_NEAR(static_cast<double>(c1 - c0) / (r1 - r0), 4.0, 0.15);
}

TEST(TrajectoryPlot, NorthIsUpAndEastIsRight) {
  // Two 20 m arms from the origin, north in red and east in green.
  const Rgb red{214, 39, 40}, green{44, 160, 44};
  const PlotTrack north{"north", {{0, 0}, {0, 20}}, red, false};
  const PlotTrack east{"east", {{0, 0}, {20, 0}}, green, false};
  const Image image = RenderTrajectoryPlot({north, east}, {"", 600, 600});
  // The red arm's column and the green arm's row: where most of their pixels are (the legend's
  // short sample lines are fewer).
  int red_col = 0, green_row = 0, most = 0;
  for (int c = 0; c < image.width; ++c) {
    const auto [r0, r1] = RowsOn(image, c, red);
    if (r1 - r0 > most) most = r1 - r0, red_col = c;
  }
  most = 0;
  for (int r = 0; r < image.height; ++r) {
    const auto [c0, c1] = ColumnsOn(image, r, green);
    if (c1 - c0 > most) most = c1 - c0, green_row = r;
  }
  const auto [north_top, north_bottom] = RowsOn(image, red_col, red);
  const auto [east_left, east_right] = ColumnsOn(image, green_row, green);
  EXPECT_NEAR(north_bottom, green_row, 3) << "the arms meet at the origin";
  EXPECT_NEAR(east_left, red_col, 3);
  EXPECT_LT(north_top, green_row - 100) << "north should be up";
  EXPECT_GT(east_right, red_col + 100) << "east should be right";
  EXPECT_NEAR(green_row - north_top, east_right - red_col, 3) << "equal arms, equal lengths";
}

TEST(TrajectoryPlot, BadInputIsRejected) {
  EXPECT_THROW(RenderTrajectoryPlot({}, {}), std::invalid_argument);
  EXPECT_THROW(RenderTrajectoryPlot({{"empty", {}, {0, 0, 0}, false}}, {}), std::invalid_argument);
  EXPECT_THROW(RenderTrajectoryPlot({{"nan", {{0, NAN}}, {0, 0, 0}, false}}, {}), std::invalid_argument);
  EXPECT_THROW(RenderTrajectoryPlot({{"p", {{0, 0}}, {0, 0, 0}, false}}, {"", 100, 100}), std::invalid_argument);
}

}  // namespace
}  // namespace sws::sim
