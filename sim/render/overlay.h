// What to draw on top of the model: markers, polylines (3D, world frame, metres) and a legend
// and caption (2D, image corners). Colours are RGBA in [0, 1]; alpha < 1 is drawn transparent.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace sws::sim {

using Rgba = std::array<float, 4>;

// A solid shape centred at `position`: a sphere of radius `radius_m`; a disc (flat vertical
// cylinder) of radius `radius_m` and thickness `height_m`; or a box with a square footprint of
// half-side `radius_m` and height `height_m`. A non-empty `label` is drawn as text beside the
// marker (always on top of the scene, white on a dark box).
struct Marker {
  enum class Shape { kSphere, kDisc, kBox };
  Shape shape = Shape::kSphere;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double radius_m = 0.25;
  double height_m = 0.05;
  Rgba rgba = {1.0f, 0.0f, 0.0f, 1.0f};
  std::string label;
};

// A path through `points`, drawn as one box per segment with a square cross-section of side
// `width_m`, each extended by width_m / 2 past both ends so joints up to 90 degrees stay closed
// (boxes cost a tenth of capsules on llvmpipe). Lift it by width_m / 2 to rest on the ground.
struct Polyline {
  std::vector<Eigen::Vector3d> points;
  double width_m = 0.1;
  Rgba rgba = {1.0f, 1.0f, 0.0f, 1.0f};
};

// A boxed key in the top-right corner: the title, then one row per entry with a colour swatch
// and its text. Nothing is drawn when both title and entries are empty.
struct Legend {
  std::string title;
  std::vector<std::pair<std::string, Rgba>> entries;
};

struct Overlay {
  std::vector<Marker> markers;
  std::vector<Polyline> lines;
  Legend legend;
  std::string caption;  // bottom-left text (e.g. scale, world name); '\n' separates lines
};

}  // namespace sws::sim
