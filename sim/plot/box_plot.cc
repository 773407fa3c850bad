#include "sim/plot/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/plot/bitmap_font.h"
#include "sim/plot/plot_axis.h"

namespace sws::sim {
namespace {

constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kInk{35, 35, 35};          // axes, box outlines, medians, whiskers, text
constexpr Rgb kMutedInk{105, 105, 105};  // the n=... counts
constexpr Rgb kGridGrey{222, 222, 222};
constexpr Rgb kBoxBlue{166, 206, 227};
constexpr Rgb kReferenceRed{214, 39, 40};
constexpr int kMarginPx = 12;  // empty border around the whole picture
constexpr int kMaxTicks = 8;
constexpr int kMinWidth = 200;
constexpr int kMinHeight = 150;

// Text scale for tick labels, series labels and the legend: larger on larger pictures.
int BaseScale(const BoxPlotStyle& style) {
  return style.width >= 640 && style.height >= 400 ? 2 : 1;
}

// The largest scale up to `preferred` (and at least 1) at which `text` fits in `available` px.
int FittingScale(const std::string& text, int preferred, int available) {
  int scale = preferred;
  while (scale > 1 && TextWidth(text, scale) > available) --scale;
  return scale;
}

int TitleScale(const BoxPlotStyle& style) {
  return FittingScale(style.title, BaseScale(style) + 1, style.width - 2 * kMarginPx);
}

bool AnyReference(const std::vector<BoxPlotSeries>& series) {
  return std::any_of(series.begin(), series.end(),
                     [](const BoxPlotSeries& s) { return s.reference.has_value(); });
}

std::string Quoted(const std::string& text) { return "\"" + text + "\""; }

void Validate(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style) {
  if (series.empty()) throw std::invalid_argument("box plot: no series to plot");
  if (style.width < kMinWidth || style.height < kMinHeight) {
    throw std::invalid_argument("box plot: image size " + std::to_string(style.width) + "x" +
                                std::to_string(style.height) + " is below the minimum " +
                                std::to_string(kMinWidth) + "x" + std::to_string(kMinHeight));
  }
  for (const BoxPlotSeries& s : series) {
    const bool finite =
        std::all_of(s.values.begin(), s.values.end(), [](double v) { return std::isfinite(v); });
    if (!finite || (s.reference && !std::isfinite(*s.reference))) {
      throw std::invalid_argument("box plot: series " + Quoted(s.label) +
                                  " has a non-finite value or reference");
    }
  }
  if ((style.y_min && !std::isfinite(*style.y_min)) ||
      (style.y_max && !std::isfinite(*style.y_max))) {
    throw std::invalid_argument("box plot: y_min and y_max must be finite");
  }
  if (style.y_min && style.y_max && *style.y_min >= *style.y_max) {
    throw std::invalid_argument("box plot: y_min (" + std::to_string(*style.y_min) +
                                ") is not below y_max (" + std::to_string(*style.y_max) + ")");
  }
}

// The axis range and ticks: the style's bounds where given; otherwise 0 (or, with negative
// data, a tick below the minimum) and the first tick at or above the maximum of all values and
// references. The step is the smallest 1, 2, 2.5 or 5 x 10^k giving at most kMaxTicks ticks.
void ChooseAxis(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style,
                BoxPlotLayout& layout) {
  double data_lo = 0.0;
  double data_hi = 0.0;
  bool any = false;
  auto include = [&](double v) {
    data_lo = any ? std::min(data_lo, v) : v;
    data_hi = any ? std::max(data_hi, v) : v;
    any = true;
  };
  for (const BoxPlotSeries& s : series) {
    for (const double v : s.values) include(v);
    if (s.reference) include(*s.reference);
  }
  double lo = style.y_min.value_or(std::min(data_lo, 0.0));
  double hi = style.y_max.value_or(data_hi);
  if (hi <= lo) {  // no spread: widen the automatic end (Validate ordered two given bounds)
    if (style.y_max) {
      lo = hi - std::max(std::abs(hi), 1.0);
    } else {
      hi = lo + std::max(std::abs(lo), 1.0);
    }
  }
  const PlotAxis axis = NiceAxis(lo, hi, kMaxTicks, style.y_min.has_value(), style.y_max.has_value());
  layout.y_min = axis.lo;
  layout.y_max = axis.hi;
  layout.y_step = axis.step;
  layout.y_ticks = axis.ticks;
}

int Row(const BoxPlotLayout& layout, double value) {
  const double fraction = (value - layout.y_min) / (layout.y_max - layout.y_min);
  return layout.plot_bottom -
         static_cast<int>(std::lround(fraction * (layout.plot_bottom - layout.plot_top)));
}

int ClampedRow(const BoxPlotLayout& layout, double value) {
  return Row(layout, std::clamp(value, layout.y_min, layout.y_max));
}

bool InRange(const BoxPlotLayout& layout, double value) {
  return value >= layout.y_min && value <= layout.y_max;
}

// Line from column x0 to x1 (inclusive), `thickness` rows centred on row y.
void HorizontalLine(Image& image, int x0, int x1, int y, int thickness, const Rgb& color) {
  FillRect(image, x0, y - thickness / 2, x1 - x0 + 1, thickness, color);
}

// Line from row y0 to y1 (inclusive, y0 <= y1), `thickness` columns centred on column x.
void VerticalLine(Image& image, int x, int y0, int y1, int thickness, const Rgb& color) {
  FillRect(image, x - thickness / 2, y0, thickness, y1 - y0 + 1, color);
}

void DashedHorizontalLine(Image& image, int x0, int x1, int y, int thickness, int dash,
                          const Rgb& color) {
  for (int x = x0; x <= x1; x += dash * 2) {
    HorizontalLine(image, x, std::min(x + dash - 1, x1), y, thickness, color);
  }
}

// A hollow circle about 1.5 px thick.
void Ring(Image& image, int cx, int cy, int radius, const Rgb& color) {
  for (int dy = -radius - 1; dy <= radius + 1; ++dy) {
    for (int dx = -radius - 1; dx <= radius + 1; ++dx) {
      if (std::abs(std::hypot(dx, dy) - radius) <= 0.75) {
        FillRect(image, cx + dx, cy + dy, 1, 1, color);
      }
    }
  }
}

// The reference marker: a red dashed line through the box, sticking out on both sides.
void DrawReference(Image& image, int x0, int x1, int y, int scale) {
  DashedHorizontalLine(image, x0, x1, y, scale + 1, 4 * scale, kReferenceRed);
}

void DrawBox(Image& image, const BoxPlotLayout& layout, int centre, const BoxStats& stats,
             int scale) {
  const int line = scale;
  const int left = centre - layout.box_width / 2;
  const int right = left + layout.box_width - 1;
  const int q1 = ClampedRow(layout, stats.q1);
  const int q3 = ClampedRow(layout, stats.q3);
  const int low = ClampedRow(layout, stats.whisker_low);
  const int high = ClampedRow(layout, stats.whisker_high);
  const int cap = layout.box_width / 4;
  VerticalLine(image, centre, high, q3, line, kInk);
  VerticalLine(image, centre, q1, low, line, kInk);
  if (InRange(layout, stats.whisker_high)) {
    HorizontalLine(image, centre - cap, centre + cap, high, line, kInk);
  }
  if (InRange(layout, stats.whisker_low)) {
    HorizontalLine(image, centre - cap, centre + cap, low, line, kInk);
  }
  // The outline straddles the box edges symmetrically; the fill is what lies inside it.
  const int outer = line / 2;
  FillRect(image, left - outer, q3 - outer, right - left + 1 + 2 * outer, q1 - q3 + 1 + 2 * outer,
           kInk);
  const int inner = line - outer;
  FillRect(image, left + inner, q3 + inner, right - left + 1 - 2 * inner, q1 - q3 + 1 - 2 * inner,
           kBoxBlue);
  if (InRange(layout, stats.median)) {
    HorizontalLine(image, left, right, Row(layout, stats.median), 3 * line, kInk);
  }
  for (const double outlier : stats.outliers) {
    if (InRange(layout, outlier)) {
      Ring(image, centre, Row(layout, outlier), 2 * scale + 1, kInk);
    }
  }
}

// Top row of the legend line, just below the title.
int LegendTop(const BoxPlotStyle& style) {
  if (style.title.empty()) return kMarginPx;
  return kMarginPx + TextHeight(TitleScale(style)) + 4 * BaseScale(style);
}

}  // namespace

BoxStats ComputeBoxStats(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("ComputeBoxStats: no values");
  if (!std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); })) {
    throw std::invalid_argument("ComputeBoxStats: a value is not finite");
  }
  std::sort(values.begin(), values.end());
  auto quantile = [&](double p) {
    const double position = p * static_cast<double>(values.size() - 1);
    const auto below = static_cast<size_t>(position);
    if (below + 1 >= values.size()) return values.back();
    return values[below] +
           (position - static_cast<double>(below)) * (values[below + 1] - values[below]);
  };
  BoxStats stats{quantile(0.25), quantile(0.5), quantile(0.75), 0.0, 0.0, {}};
  const double reach = 1.5 * (stats.q3 - stats.q1);
  const auto first_inside = std::lower_bound(values.begin(), values.end(), stats.q1 - reach);
  const auto last_inside = std::upper_bound(values.begin(), values.end(), stats.q3 + reach) - 1;
  // Matplotlib's rule: a whisker never reaches into the box.
  stats.whisker_low = std::min(*first_inside, stats.q1);
  stats.whisker_high = std::max(*last_inside, stats.q3);
  for (const double v : values) {
    if (v < stats.whisker_low || v > stats.whisker_high) stats.outliers.push_back(v);
  }
  return stats;
}

BoxPlotLayout ComputeBoxPlotLayout(const std::vector<BoxPlotSeries>& series,
                                   const BoxPlotStyle& style) {
  Validate(series, style);
  const int scale = BaseScale(style);
  BoxPlotLayout layout{};
  ChooseAxis(series, style, layout);
  const int decimals = DecimalsFor(layout.y_step);
  int tick_label_width = 0;
  for (const double tick : layout.y_ticks) {
    tick_label_width = std::max(tick_label_width, TextWidth(FormatValue(tick, decimals), scale));
  }
  const int y_label_width = style.y_label.empty() ? 0 : TextHeight(scale) + 6 * scale;
  layout.plot_left = kMarginPx + y_label_width + tick_label_width + 7 * scale;
  layout.plot_right = style.width - 1 - kMarginPx;
  layout.plot_top = LegendTop(style) + (AnyReference(series) ? TextHeight(scale) + 4 * scale : 0) +
                    kCapHeight * scale / 2 + 2;
  layout.plot_bottom = style.height - 1 - kMarginPx - 2 * TextHeight(scale) - 7 * scale;
  const double slot = static_cast<double>(layout.plot_right - layout.plot_left) /
                      static_cast<double>(series.size());
  layout.box_width = std::max(3, static_cast<int>(slot / 2));
  for (size_t i = 0; i < series.size(); ++i) {
    layout.box_centres.push_back(
        layout.plot_left + static_cast<int>(std::lround(slot * (static_cast<double>(i) + 0.5))));
  }
  return layout;
}

Image RenderBoxPlot(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style) {
  const BoxPlotLayout layout = ComputeBoxPlotLayout(series, style);
  const int scale = BaseScale(style);
  Image image;
  image.width = style.width;
  image.height = style.height;
  image.rgb.resize(static_cast<size_t>(style.width) * static_cast<size_t>(style.height) * 3);
  FillRect(image, 0, 0, image.width, image.height, kBackground);

  // Grid, ticks and tick labels, then the frame over the grid's ends.
  const int decimals = DecimalsFor(layout.y_step);
  for (const double tick : layout.y_ticks) {
    const int row = Row(layout, tick);
    HorizontalLine(image, layout.plot_left, layout.plot_right, row, 1, kGridGrey);
    HorizontalLine(image, layout.plot_left - 3 * scale, layout.plot_left, row, 1, kInk);
    const std::string text = FormatValue(tick, decimals);
    DrawText(image, layout.plot_left - 5 * scale - TextWidth(text, scale),
             row - kCapHeight * scale / 2, text, kInk, scale);
  }
  HorizontalLine(image, layout.plot_left, layout.plot_right, layout.plot_top, 1, kInk);
  HorizontalLine(image, layout.plot_left, layout.plot_right, layout.plot_bottom, 1, kInk);
  VerticalLine(image, layout.plot_left, layout.plot_top, layout.plot_bottom, 1, kInk);
  VerticalLine(image, layout.plot_right, layout.plot_top, layout.plot_bottom, 1, kInk);

  // Boxes, references and the labels under them.
  const int slot = (layout.plot_right - layout.plot_left) / static_cast<int>(series.size());
  int label_scale = scale;
  for (const BoxPlotSeries& s : series) {
    label_scale = std::min(label_scale, FittingScale(s.label, scale, slot - 2 * scale));
  }
  for (size_t i = 0; i < series.size(); ++i) {
    const BoxPlotSeries& s = series[i];
    const int centre = layout.box_centres[i];
    if (!s.values.empty()) DrawBox(image, layout, centre, ComputeBoxStats(s.values), scale);
    if (s.reference && InRange(layout, *s.reference)) {
      const int reach = layout.box_width / 2 + layout.box_width / 4;
      DrawReference(image, centre - reach, centre + reach, Row(layout, *s.reference), scale);
    }
    const int label_top = layout.plot_bottom + 4 * scale;
    DrawText(image, centre - TextWidth(s.label, label_scale) / 2, label_top, s.label, kInk,
             label_scale);
    const std::string count = "n=" + std::to_string(s.values.size());
    DrawText(image, centre - TextWidth(count, label_scale) / 2,
             label_top + TextHeight(label_scale) + 3 * scale, count, kMutedInk, label_scale);
  }

  // Title, y-axis label and legend.
  const int title_scale = TitleScale(style);
  DrawText(image, (style.width - TextWidth(style.title, title_scale)) / 2, kMarginPx, style.title,
           kInk, title_scale);
  const int plot_height = layout.plot_bottom - layout.plot_top;
  const int y_label_scale = FittingScale(style.y_label, scale, plot_height);
  DrawTextRotatedCcw(image, kMarginPx,
                     layout.plot_top + (plot_height - TextWidth(style.y_label, y_label_scale)) / 2,
                     style.y_label, kInk, y_label_scale);
  if (AnyReference(series)) {
    const int text_left = layout.plot_right - TextWidth(style.reference_label, scale);
    const int top = LegendTop(style);
    DrawText(image, text_left, top, style.reference_label, kInk, scale);
    const int sample_right = text_left - 6 * scale - 1;  // three dashes, then a gap
    DrawReference(image, sample_right - 20 * scale + 1, sample_right, top + kCapHeight * scale / 2,
                  scale);
  }
  return image;
}

void WriteBoxPlotPng(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style,
                     const std::filesystem::path& file) {
  WritePng(RenderBoxPlot(series, style), file);
}

}  // namespace sws::sim
