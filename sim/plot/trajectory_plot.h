// Paths seen from above, drawn in software (like the paper's Fig. 2, GPS against the true
// path): each track a line or a string of dots in map metres, the same scale on both axes, a
// metre grid, a legend and a title.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/plot/bitmap_font.h"
#include "sim/plot/image.h"

namespace sws::sim {

struct PlotTrack {
  std::string label;                    // in the legend
  std::vector<Eigen::Vector2d> points;  // map frame (m), in order
  Rgb color{35, 35, 35};
  bool dots = false;                    // dots at the points instead of a line through them
};

struct TrajectoryPlotStyle {
  std::string title;
  int width = 1000;   // pixels, at least 300
  int height = 800;   // pixels, at least 240
};

// The tracks drawn in the order given (later ones on top). Throws std::invalid_argument when no
// track has a point, a point is not finite, or the picture is too small.
Image RenderTrajectoryPlot(const std::vector<PlotTrack>& tracks, const TrajectoryPlotStyle& style);

// RenderTrajectoryPlot written as a PNG (see WritePng for the file errors it throws).
void WriteTrajectoryPlotPng(const std::vector<PlotTrack>& tracks, const TrajectoryPlotStyle& style,
                            const std::filesystem::path& file);

}  // namespace sws::sim
