#include "sim/plot/trajectory_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <stdexcept>

#include "sim/plot/plot_axis.h"

namespace sws::sim {
namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{35, 35, 35};
constexpr Rgb kGridGrey{225, 225, 225};
constexpr int kMarginPx = 12;
constexpr int kScale = 2;  // text
constexpr int kMaxTicks = 9;

// A square `thickness` px wide at every pixel of the segment (a thick Bresenham line).
void Segment(Image& image, int x0, int y0, int x1, int y1, int thickness, const Rgb& color) {
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  for (int err = dx + dy;;) {
    FillRect(image, x0 - thickness / 2, y0 - thickness / 2, thickness, thickness, color);
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

void Dot(Image& image, int cx, int cy, int radius, const Rgb& color) {
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx)
      if (dx * dx + dy * dy <= radius * radius) FillRect(image, cx + dx, cy + dy, 1, 1, color);
}

}  // namespace

Image RenderTrajectoryPlot(const std::vector<PlotTrack>& tracks, const TrajectoryPlotStyle& style) {
  if (style.width < 300 || style.height < 240)
    throw std::invalid_argument("trajectory plot: at least 300 x 240 pixels, not " + std::to_string(style.width) + " x " +
                                std::to_string(style.height));
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = Eigen::Vector2d::Constant(-INFINITY);
  for (const PlotTrack& t : tracks)
    for (const Eigen::Vector2d& p : t.points) {
      if (!p.allFinite()) throw std::invalid_argument("trajectory plot: track '" + t.label + "' has a point that is not finite");
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
  if (!(lo.x() <= hi.x())) throw std::invalid_argument("trajectory plot: no track has a point");

  Image image;
  image.width = style.width;
  image.height = style.height;
  image.rgb.assign(static_cast<size_t>(style.width) * style.height * 3, 0);
  FillRect(image, 0, 0, style.width, style.height, kBackground);

  // The frame: below the title, right of the y tick labels, above the x tick labels.
  const int text_h = TextHeight(kScale);
  const int top = kMarginPx + (style.title.empty() ? 0 : text_h + kMarginPx);
  const int bottom = style.height - kMarginPx - 2 * text_h - kMarginPx;
  const int left = kMarginPx + TextWidth("-0000", kScale) + kMarginPx;
  const int right = style.width - kMarginPx;
  // The same metres per pixel both ways, the data centred, 5 % padding.
  const Eigen::Vector2d centre = (lo + hi) / 2;
  const Eigen::Vector2d span = ((hi - lo) * 1.1).cwiseMax(Eigen::Vector2d::Constant(1.0));
  const double px_per_m = std::min((right - left) / span.x(), (bottom - top) / span.y());
  const double half_w = (right - left) / px_per_m / 2, half_h = (bottom - top) / px_per_m / 2;
  const PlotAxis x_axis = NiceAxis(centre.x() - half_w, centre.x() + half_w, kMaxTicks, true, true);
  const PlotAxis y_axis = NiceAxis(centre.y() - half_h, centre.y() + half_h, kMaxTicks, true, true);
  const auto col = [&](double x) { return left + static_cast<int>(std::lround((x - x_axis.lo) * px_per_m)); };
  const auto row = [&](double y) { return bottom - static_cast<int>(std::lround((y - y_axis.lo) * px_per_m)); };

  const int decimals = DecimalsFor(std::max(x_axis.step, y_axis.step));
  for (double x : x_axis.ticks) {
    Segment(image, col(x), top, col(x), bottom, 1, kGridGrey);
    const std::string label = FormatValue(x, decimals);
    DrawText(image, col(x) - TextWidth(label, kScale) / 2, bottom + kMarginPx / 2, label, kInk, kScale);
  }
  for (double y : y_axis.ticks) {
    Segment(image, left, row(y), right, row(y), 1, kGridGrey);
    const std::string label = FormatValue(y, decimals);
    DrawText(image, left - kMarginPx / 2 - TextWidth(label, kScale), row(y) - text_h / 2, label, kInk, kScale);
  }
  const std::string unit = "x, y in metres (map frame: east, north)";
  DrawText(image, (left + right - TextWidth(unit, kScale)) / 2, bottom + kMarginPx / 2 + text_h, unit, kInk, kScale);
  if (!style.title.empty()) DrawText(image, left, kMarginPx, style.title, kInk, kScale);

  for (const PlotTrack& t : tracks) {
    for (size_t i = 0; i < t.points.size(); ++i) {
      const int c = col(t.points[i].x()), r = row(t.points[i].y());
      if (t.dots) {
        Dot(image, c, r, 3, t.color);
      } else if (i > 0) {
        Segment(image, col(t.points[i - 1].x()), row(t.points[i - 1].y()), c, r, 2, t.color);
      }
    }
  }
  // The frame on top of the tracks, then the legend in the top-right corner.
  Segment(image, left, top, right, top, 1, kInk);
  Segment(image, left, bottom, right, bottom, 1, kInk);
  Segment(image, left, top, left, bottom, 1, kInk);
  Segment(image, right, top, right, bottom, 1, kInk);
  int legend_w = 0;
  for (const PlotTrack& t : tracks) legend_w = std::max(legend_w, TextWidth(t.label, kScale));
  legend_w += 40 + 3 * kMarginPx / 2;
  const int line_h = text_h + 6, legend_h = static_cast<int>(tracks.size()) * line_h + kMarginPx;
  // The legend goes in the corner of the frame that hides the fewest points.
  int lx = 0, ly = 0;
  size_t fewest = SIZE_MAX;
  for (const auto& [x, y] : {std::pair{right - kMarginPx - legend_w, top + kMarginPx}, {left + kMarginPx, top + kMarginPx},
                             {right - kMarginPx - legend_w, bottom - kMarginPx - legend_h},
                             {left + kMarginPx, bottom - kMarginPx - legend_h}}) {
    size_t hidden = 0;
    for (const PlotTrack& t : tracks)
      for (const Eigen::Vector2d& p : t.points) {
        const int c = col(p.x()), r = row(p.y());
        hidden += c >= x && c <= x + legend_w && r >= y && r <= y + legend_h;
      }
    if (hidden < fewest) fewest = hidden, lx = x, ly = y;
  }
  FillRect(image, lx, ly, legend_w, legend_h, kBackground);
  for (int k = 0; k < static_cast<int>(tracks.size()); ++k) {
    const PlotTrack& t = tracks[static_cast<size_t>(k)];
    const int y = ly + kMarginPx / 2 + k * line_h + text_h / 2;
    if (t.dots) {
      for (int x = lx + 10; x <= lx + 40; x += 10) Dot(image, x, y, 3, t.color);
    } else {
      Segment(image, lx + 8, y, lx + 42, y, 3, t.color);
    }
    DrawText(image, lx + 50, y - text_h / 2, t.label, kInk, kScale);
  }
  Segment(image, lx, ly, lx + legend_w, ly, 1, kInk);
  Segment(image, lx, ly + legend_h, lx + legend_w, ly + legend_h, 1, kInk);
  Segment(image, lx, ly, lx, ly + legend_h, 1, kInk);
  Segment(image, lx + legend_w, ly, lx + legend_w, ly + legend_h, 1, kInk);
  return image;
}

void WriteTrajectoryPlotPng(const std::vector<PlotTrack>& tracks, const TrajectoryPlotStyle& style,
                            const std::filesystem::path& file) {
  WritePng(RenderTrajectoryPlot(tracks, style), file);
}

}  // namespace sws::sim
