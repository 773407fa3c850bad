#include "sim/sensors/tof_camera_model.h"

#include <cmath>

namespace sws::sim {
namespace {

// Ground, landmarks, structure, pedestrians and crowns, as the lidar.
constexpr mjtByte kCameraGroups[mjNGROUP] = {1, 1, 1, 1, 1, 0};

}  // namespace

TofCameraModel::TofCameraModel(const robot::TofCameraSpec& spec, RandomStream random)
    : spec_(spec), random_(std::move(random)), period_(Duration::Seconds(1.0 / spec.rate_hz)) {
  const double tx = std::tan(spec.horizontal_fov_rad / 2), ty = std::tan(spec.vertical_fov_rad / 2);
  for (int r = 0; r < spec.height; ++r) {
    for (int c = 0; c < spec.width; ++c) {
      const double u = 1.0 - 2.0 * (c + 0.5) / spec.width;   // +1 at the left edge
      const double v = 1.0 - 2.0 * (r + 0.5) / spec.height;  // +1 at the top edge
      directions_.push_back(Eigen::Vector3d(1.0, u * tx, v * ty).normalized());
    }
  }
}

std::optional<msgs::DepthImage> TofCameraModel::Sample(Time now, const Rigid3d& pose, const RayCaster& rays) {
  if (now < next_) return std::nullopt;
  next_ = next_ + period_;
  msgs::DepthImage img;
  img.stamp = now;
  img.frame_id = spec_.name;
  img.width = spec_.width;
  img.height = spec_.height;
  img.horizontal_fov_rad = spec_.horizontal_fov_rad;
  img.vertical_fov_rad = spec_.vertical_fov_rad;
  img.range_m.assign(directions_.size(), std::numeric_limits<float>::infinity());
  const mjtNum pnt[3] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
  for (size_t k = 0; k < directions_.size(); ++k) {
    const Eigen::Vector3d d = pose.rotation() * directions_[k];
    const mjtNum vec[3] = {d.x(), d.y(), d.z()};
    int geom = -1;
    const double r = rays.Cast(pnt, vec, kCameraGroups, 1, -1, &geom, spec_.range_max_m);
    if (geom < 0) continue;
    const double noisy = r + spec_.range_sigma_m * random_.Normal();
    if (noisy > 0 && noisy <= spec_.range_max_m) img.range_m[k] = static_cast<float>(noisy);
  }
  return img;
}

}  // namespace sws::sim
