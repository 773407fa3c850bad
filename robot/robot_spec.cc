#include "robot/robot_spec.h"

#include <fmt/format.h>

#include <set>

namespace sws::robot {
namespace {

constexpr auto Check = CheckConfig;

void CheckMount(const MountSpec& m, const std::string& file, const std::string& key) {
  Check(m.xyz_m.size() == 3, file, key + ".xyz_m", "expected [x, y, z]");
  Check(m.rpy_rad.size() == 3, file, key + ".rpy_rad", "expected [roll, pitch, yaw]");
}

void Validate(const RobotSpec& r, const std::string& file) {
  const BaseSpec& b = r.base;
  if (b.kinematics == "tricycle") {
    Check(b.wheelbase_m > 0, file, "base.wheelbase_m", "a tricycle needs a wheelbase");
    Check(b.front_wheel_radius_m > 0, file, "base.front_wheel_radius_m", "a tricycle needs a front wheel");
  }
  Check(b.track_width_m < b.width_m + 0.2, file, "base.track_width_m", "is wider than the robot");
  std::set<std::string> names;
  for (size_t i = 0; i < r.lidars.size(); ++i) {
    const LidarSpec& l = r.lidars[i];
    const std::string key = fmt::format("lidars[{}]", i);
    CheckMount(l.mount, file, key + ".mount");
    Check(l.range_min_m < l.range_max_m, file, key + ".range_max_m", "must exceed range_min_m");
    Check(names.insert(l.name).second, file, key + ".name", fmt::format("'{}' is used twice", l.name));
  }
  for (size_t i = 0; i < r.tof_cameras.size(); ++i) {
    CheckMount(r.tof_cameras[i].mount, file, fmt::format("tof_cameras[{}].mount", i));
    Check(names.insert(r.tof_cameras[i].name).second, file, fmt::format("tof_cameras[{}].name", i), "is used twice");
  }
  for (size_t i = 0; i < r.imus.size(); ++i) CheckMount(r.imus[i].mount, file, fmt::format("imus[{}].mount", i));
  for (size_t i = 0; i < r.gps.size(); ++i) CheckMount(r.gps[i].mount, file, fmt::format("gps[{}].mount", i));
  Check(r.servo.lower_rad < r.servo.upper_rad, file, "servo.upper_rad", "must exceed servo.lower_rad");
}

}  // namespace

RobotSpec LoadRobotSpec(const std::filesystem::path& file) {
  RobotSpec spec = LoadConfigFile<RobotSpec>(file);
  Validate(spec, file.string());
  return spec;
}

std::filesystem::path RobotSpecPath(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || name_or_path.ends_with(".yaml")) return name_or_path;
  const std::filesystem::path shipped = std::filesystem::path(SWS_SOURCE_DIR) / "robot" / (name_or_path + ".yaml");
  if (!std::filesystem::exists(shipped)) {
    throw InputError(fmt::format("unknown robot '{}': expected wheelchair, trike or a path to a robot YAML", name_or_path));
  }
  return shipped;
}

}  // namespace sws::robot
