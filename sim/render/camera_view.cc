#include "sim/render/camera_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

void Require(bool ok, const std::string& what) {
  if (!ok) throw InputError("camera view: " + what);
}

}  // namespace

void ValidateCameraView(const CameraView& view) {
  Require(view.lookat.allFinite(), "lookat must be finite");
  Require(std::isfinite(view.distance_m) && view.distance_m > 0,
          "distance_m must be > 0 (got " + std::to_string(view.distance_m) + ")");
  Require(std::isfinite(view.azimuth_deg) && std::isfinite(view.elevation_deg),
          "azimuth_deg and elevation_deg must be finite");
  Require(view.fovy_deg > 0 && view.fovy_deg < 180,
          "fovy_deg must be in (0, 180) (got " + std::to_string(view.fovy_deg) + ")");
  Require(view.znear_m > 0, "znear_m must be > 0 (got " + std::to_string(view.znear_m) + ")");
  Require(std::isfinite(view.zfar_m) && view.zfar_m > view.znear_m,
          "zfar_m must be > znear_m (got znear_m " + std::to_string(view.znear_m) + ", zfar_m " +
              std::to_string(view.zfar_m) + ")");
}

CameraView TopDownView(const Eigen::Vector3d& center, double view_height_m, double depth_range_m,
                       double fovy_deg) {
  Require(view_height_m > 0, "view_height_m must be > 0");
  Require(depth_range_m > 0, "depth_range_m must be > 0");
  CameraView view;
  view.lookat = center;
  view.azimuth_deg = 90.0;
  view.elevation_deg = -90.0;
  view.fovy_deg = fovy_deg;
  view.distance_m = 0.5 * view_height_m / std::tan(0.5 * fovy_deg * kDegToRad);
  view.znear_m = std::max(0.01, view.distance_m - depth_range_m);
  view.zfar_m = view.distance_m + depth_range_m;
  ValidateCameraView(view);
  return view;
}

CameraFrame CameraFrameOf(const CameraView& view) {
  // Same formulas as mjv_updateCamera for mjCAMERA_FREE (MuJoCo 2.2.2).
  const double ca = std::cos(view.azimuth_deg * kDegToRad);
  const double sa = std::sin(view.azimuth_deg * kDegToRad);
  const double ce = std::cos(view.elevation_deg * kDegToRad);
  const double se = std::sin(view.elevation_deg * kDegToRad);
  CameraFrame frame;
  frame.forward = Eigen::Vector3d(ce * ca, ce * sa, se);
  frame.up = Eigen::Vector3d(-se * ca, -se * sa, ce);
  frame.right = Eigen::Vector3d(sa, -ca, 0.0);
  frame.position = view.lookat - view.distance_m * frame.forward;
  return frame;
}

std::optional<Eigen::Vector2d> ProjectToPixel(const CameraView& view, int width, int height,
                                              const Eigen::Vector3d& point_world) {
  const CameraFrame frame = CameraFrameOf(view);
  const Eigen::Vector3d d = point_world - frame.position;
  const double depth = d.dot(frame.forward);
  if (!(depth > 0)) return std::nullopt;
  // Symmetric frustum: half height tan(fovy/2) at unit depth, half width scaled by the aspect.
  const double half_h = std::tan(0.5 * view.fovy_deg * kDegToRad);
  const double half_w = half_h * static_cast<double>(width) / static_cast<double>(height);
  const double ndc_x = d.dot(frame.right) / depth / half_w;  // -1 left edge, +1 right edge
  const double ndc_y = d.dot(frame.up) / depth / half_h;     // -1 bottom edge, +1 top edge
  return Eigen::Vector2d(0.5 * (ndc_x + 1.0) * width, 0.5 * (1.0 - ndc_y) * height);
}

}  // namespace sws::sim
