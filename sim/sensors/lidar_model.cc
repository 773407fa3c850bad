#include "sim/sensors/lidar_model.h"

#include <cmath>
#include <numbers>

#include "worlds/materials.h"

namespace sws::sim {
namespace {

// Groups a lidar sees (worlds/scene_geom.h): ground, landmarks, structure, pedestrians, crowns.
constexpr mjtByte kLidarGroups[mjNGROUP] = {1, 1, 1, 1, 1, 0};

}  // namespace

std::vector<float> GeomAlbedos(const mjModel* m) {
  std::vector<float> out(m->ngeom, 0.5f);
  for (int g = 0; g < m->ngeom; ++g) {
    const int mat = m->geom_matid[g];
    if (mat < 0) continue;
    const std::string name = mj_id2name(m, mjOBJ_MATERIAL, mat);
    for (const worlds::Material& w : worlds::MaterialPalette()) {
      if (w.name == name) out[g] = static_cast<float>(w.lidar_albedo);
    }
  }
  return out;
}

LidarModel::LidarModel(const robot::LidarSpec& spec, const mjModel* model, RandomStream random)
    : spec_(spec), albedo_(GeomAlbedos(model)), random_(std::move(random)), period_(Duration::Seconds(1.0 / spec.rate_hz)) {
  // The beams sweep fov out of a full mirror turn per period.
  beam_dt_ = Duration::Seconds(period_.seconds() * (spec.fov_rad / (2 * std::numbers::pi)) / std::max(1, spec.beams - 1));
  StartScan(Time());
}

void LidarModel::StartScan(Time start) {
  scan_ = msgs::LaserScan();
  scan_.stamp = start;
  scan_.frame_id = spec_.name;
  scan_.angle_min_rad = -spec_.fov_rad / 2;
  scan_.angle_increment_rad = spec_.fov_rad / std::max(1, spec_.beams - 1);
  scan_.time_increment = beam_dt_;
  scan_.range_min_m = spec_.range_min_m;
  scan_.range_max_m = spec_.range_max_m;
  scan_.ranges_m.assign(spec_.beams, msgs::LaserScan::kNoReturn);
  scan_.intensities.assign(spec_.beams, 0.0f);
  next_beam_ = 0;
}

std::optional<msgs::LaserScan> LidarModel::Advance(Time now, const Rigid3d& pose_before, Time before,
                                                   const Rigid3d& pose_now, const RayCaster& rays) {
  const double span = (now - before).seconds();
  while (next_beam_ < static_cast<size_t>(spec_.beams) && scan_.BeamTime(next_beam_) <= now) {
    const size_t i = next_beam_++;
    const double u = span > 0 ? std::clamp((scan_.BeamTime(i) - before).seconds() / span, 0.0, 1.0) : 1.0;
    const Rigid3d pose = Interpolate(pose_before, pose_now, u);
    const double angle = scan_.BeamAngle(i) + spec_.angle_jitter_rad * random_.Normal();
    const Eigen::Vector3d dir = pose.rotation() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    const mjtNum pnt[3] = {pose.translation().x(), pose.translation().y(), pose.translation().z()};
    const mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
    int geom = -1;
    const double d = rays.Cast(pnt, vec, kLidarGroups, 1, -1, &geom, spec_.range_max_m);
    if (geom < 0 || d < spec_.range_min_m) continue;
    const float albedo = albedo_[geom];
    if (albedo < spec_.min_albedo && random_.Bernoulli(spec_.dropout_probability)) continue;
    const double r = d + spec_.range_sigma_m * random_.Normal();
    if (r < spec_.range_min_m || r > spec_.range_max_m) continue;
    scan_.ranges_m[i] = static_cast<float>(r);
    scan_.intensities[i] = static_cast<float>(albedo / (1.0 + (r / 20.0) * (r / 20.0)));
  }
  if (next_beam_ < static_cast<size_t>(spec_.beams)) return std::nullopt;
  msgs::LaserScan done = std::move(scan_);
  ++scan_index_;
  StartScan(Time() + period_ * scan_index_);
  return done;
}

}  // namespace sws::sim
