// Box plots (Tukey style, as in a paper's figure) drawn in software into an Image or a PNG file:
// one box per series with whiskers and outliers, an optional reference value per series (e.g.
// the value a paper reports) drawn as a red dashed line, a titled y axis with "nice" ticks.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sim/plot/image.h"

namespace sws::sim {

struct BoxPlotSeries {
  std::string label;                // shown under the box
  std::vector<double> values;       // any order; may be empty (then only the label and n=0)
  std::optional<double> reference;  // e.g. the paper's value for this group
};

struct BoxPlotStyle {
  std::string title;
  std::string y_label;
  std::string reference_label = "paper";  // legend text for the reference lines
  int width = 960;                        // pixels, at least 200
  int height = 600;                       // pixels, at least 150
  // Axis range; each defaults to 0 (or, with negative data, a nice value below the minimum)
  // and to a nice value above the maximum of all values and references.
  std::optional<double> y_min, y_max;
};

struct BoxStats {
  double q1, median, q3;
  double whisker_low, whisker_high;  // most extreme values within 1.5 IQR of the box
  std::vector<double> outliers;      // ascending
};

// Quartiles by linear interpolation between order statistics (numpy's default). Throws
// std::invalid_argument when `values` is empty or holds a non-finite value.
BoxStats ComputeBoxStats(std::vector<double> values);

// Where RenderBoxPlot puts things, in image pixels (rows from the top), and the axis it uses.
struct BoxPlotLayout {
  int plot_left, plot_top, plot_right, plot_bottom;  // the plot frame, edges inclusive
  double y_min, y_max;                               // values at plot_bottom and plot_top
  double y_step;                                     // tick spacing: 1, 2, 2.5 or 5 x 10^k
  std::vector<double> y_ticks;   // ascending, 4 to 8 of them (5 to 8 on an automatic range)
  std::vector<int> box_centres;  // column of each series' box centre
  int box_width;
};

// The layout RenderBoxPlot uses for these inputs. Throws std::invalid_argument naming the
// problem when `series` is empty, the size is below 200 x 150, the range is empty or inverted,
// or a value or reference is not finite.
BoxPlotLayout ComputeBoxPlotLayout(const std::vector<BoxPlotSeries>& series,
                                   const BoxPlotStyle& style);

// The box plot as a style.width x style.height image. Parts beyond a given axis range are cut
// at the frame (boxes, whiskers) or left out (medians, outliers, references). Throws as
// ComputeBoxPlotLayout.
Image RenderBoxPlot(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style);

// RenderBoxPlot written as a PNG (see WritePng for the file errors it throws).
void WriteBoxPlotPng(const std::vector<BoxPlotSeries>& series, const BoxPlotStyle& style,
                     const std::filesystem::path& file);

}  // namespace sws::sim
