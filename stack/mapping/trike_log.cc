#include "stack/mapping/trike_log.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "stack/common/error.h"

namespace sws::mapping {

const Rigid3d& TrikeGeometry::BaseFromSensor(const std::string& stream) const {
  const auto it = base_from_sensor.find(stream);
  SWS_CHECK(it != base_from_sensor.end(), "no mount for stream " + stream);
  return it->second;
}

namespace {

using nlohmann::json;

const json& Field(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": missing '" + key + "'");
  return j.at(key);
}

double Number(const json& j, const std::string& key, const std::string& where) {
  const json& v = Field(j, key, where);
  if (!v.is_number()) throw InputError(where + ": '" + key + "' is not a number");
  return v.get<double>();
}

Eigen::Vector3d Vector3(const json& j, const std::string& key, const std::string& where) {
  const json& v = Field(j, key, where);
  if (!v.is_array() || v.size() != 3) throw InputError(where + ": '" + key + "' is not a list of 3 numbers");
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

Rigid3d Mount(const json& sensor, const std::string& where) {
  const json& mount = Field(sensor, "mount", where);
  const Eigen::Vector3d xyz = Vector3(mount, "xyz_m", where + ".mount");
  const Eigen::Vector3d rpy = mount.contains("rpy_rad") ? Vector3(mount, "rpy_rad", where + ".mount")
                                                         : Eigen::Vector3d::Zero();
  return Rigid3d::FromRollPitchYaw(xyz, rpy.x(), rpy.y(), rpy.z());
}

}  // namespace

TrikeGeometry ReadTrikeGeometry(const io::Recording& log, const TrikeStreams& streams) {
  const std::string file = log.name();
  for (const std::string* s : {&streams.wheel_ticks, &streams.imu, &streams.gps, &streams.lidar_left,
                               &streams.lidar_right, &streams.lidar_rear}) {
    const io::StreamInfo& info = log.Stream(*s);  // throws naming the missing stream
    if (info.count == 0) throw InputError(file + ": stream '" + *s + "' is empty");
  }
  TrikeGeometry g;
  const std::optional<std::string> origin = log.Metadata("map_origin");
  if (!origin) throw InputError(file + ": metadata has no 'map_origin' (the map frame's geographic origin)");
  json o;
  try {
    o = json::parse(*origin);
  } catch (const json::exception& e) {
    throw InputError(file + ": metadata 'map_origin' is not JSON: " + e.what());
  }
  g.origin.latitude_deg = Number(o, "latitude_deg", file + ": map_origin");
  g.origin.longitude_deg = Number(o, "longitude_deg", file + ": map_origin");
  if (o.contains("altitude_m")) g.origin.altitude_m = Number(o, "altitude_m", file + ": map_origin");

  const std::optional<std::string> configs_text = log.Metadata("sensor_configs");
  if (!configs_text) throw InputError(file + ": metadata has no 'sensor_configs'");
  json configs;
  try {
    configs = json::parse(*configs_text);
  } catch (const json::exception& e) {
    throw InputError(file + ": metadata 'sensor_configs' is not JSON: " + e.what());
  }
  const std::string where = file + ": sensor_configs";
  const json& base = Field(configs, "base", where);
  g.wheel_radius_m = Number(base, "wheel_radius_m", where + ".base");
  g.track_width_m = Number(base, "track_width_m", where + ".base");
  if (g.wheel_radius_m <= 0 || g.track_width_m <= 0) throw InputError(where + ".base: wheel radius and track must be > 0");
  for (const std::string* s : {&streams.imu, &streams.lidar_left, &streams.lidar_right, &streams.lidar_rear}) {
    g.base_from_sensor[*s] = Mount(Field(configs, *s, where), where + "." + *s);
  }
  g.base_from_gps_antenna = Mount(Field(configs, streams.gps, where), where + "." + streams.gps).translation();
  const json& rear = Field(configs, streams.lidar_rear, where);
  g.lidar_range_sigma_m = Number(rear, "range_sigma_m", where + "." + streams.lidar_rear);
  const double beams = Number(rear, "beams", where + "." + streams.lidar_rear);
  const double fov = Number(rear, "fov_rad", where + "." + streams.lidar_rear);
  g.lidar_bearing_sigma_rad = beams > 1 ? fov / (beams - 1) / std::sqrt(12.0) : 0.01;
  return g;
}

WheelStep EncoderStep(const msgs::WheelTicks& last, const msgs::WheelTicks& now, const TrikeGeometry& geometry) {
  const double per_tick = 2.0 * M_PI * geometry.wheel_radius_m / std::max(1, now.ticks_per_revolution);
  const double dl_left = static_cast<double>(now.left_ticks - last.left_ticks) * per_tick;
  const double dl_right = static_cast<double>(now.right_ticks - last.right_ticks) * per_tick;
  return {(dl_left + dl_right) / 2, (dl_right - dl_left) / geometry.track_width_m};
}

}  // namespace sws::mapping
