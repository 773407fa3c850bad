#include "sim/vehicle/robot_mjcf.h"

#include <fmt/format.h>

#include <cmath>

namespace sws::sim {
namespace {

std::string V(const Eigen::Vector3d& v) { return fmt::format("{:.6f} {:.6f} {:.6f}", v.x(), v.y(), v.z()); }
std::string Q(const Eigen::Quaterniond& q) { return fmt::format("{:.9f} {:.9f} {:.9f} {:.9f}", q.w(), q.x(), q.y(), q.z()); }

Eigen::Quaterniond Rpy(const std::vector<double>& rpy) {
  return Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX());
}

std::string Site(const std::string& name, const robot::MountSpec& m) {
  return fmt::format("      <site name=\"{}\" pos=\"{}\" quat=\"{}\" size=\"0.03\" rgba=\"1 0.4 0 1\" group=\"{}\"/>\n", name,
                     V({m.xyz_m[0], m.xyz_m[1], m.xyz_m[2]}), Q(Rpy(m.rpy_rad)), kRobotGeomGroup);
}

// Robot geoms collide with the ground (contype 1) but not with each other or the scenery.
constexpr const char* kCollide = "contype=\"2\" conaffinity=\"1\"";
constexpr const char* kVisual = "contype=\"0\" conaffinity=\"0\"";

// A driven or passive wheel body at `pos` (base frame) spinning about its y axis.
std::string Wheel(const std::string& joint, const Eigen::Vector3d& pos, double radius, double mass, double friction,
                  const char* indent) {
  return fmt::format(
      "{0}<body name=\"{1}_body\" pos=\"{2}\">\n"
      "{0}  <joint name=\"{1}\" type=\"hinge\" axis=\"0 1 0\" armature=\"0.1\" damping=\"0.02\"/>\n"
      "{0}  <geom name=\"{1}_tire\" type=\"sphere\" size=\"{3:.4f}\" mass=\"{4:.3f}\" friction=\"{5:.3f} 0.01 0.001\" "
      "group=\"{6}\" rgba=\"0.05 0.05 0.05 0\" {7}/>\n"
      "{0}  <geom name=\"{1}_look\" type=\"cylinder\" size=\"{3:.4f} 0.035\" quat=\"0.7071068 0.7071068 0 0\" mass=\"0\" "
      "group=\"{6}\" rgba=\"0.08 0.08 0.08 1\" {8}/>\n"
      "{0}</body>\n",
      indent, joint, V(pos), radius, mass, friction, kRobotGeomGroup, kCollide, kVisual);
}

// The differential base's four casters, each on a sprung vertical slide: at rest on level ground
// (slide at 0) the springs carry `caster_load_share` of the weight, and they give 4 cm before the
// caster meets its stop, so a dip or a bump moves load between casters and drive wheels instead
// of lifting the drive wheels off. Frictionless (condim 1): a swivel caster rolls any way.
std::string Casters(const robot::BaseSpec& b) {
  constexpr double kGravity = 9.81, kCasterMass = 0.5, kTravel = 0.04;
  const double k = b.caster_stiffness_npm;
  const double preload = b.caster_load_share * b.mass_kg * kGravity / 4;  // N per caster
  const double squeeze = preload / k;                                   // spring compression at rest (m)
  // Near-critical damping of the chair's quarter mass on the spring.
  const double damping = 2.0 * std::sqrt(k * b.mass_kg / 4);
  std::string w;
  const double half_track = b.track_width_m / 2;
  for (double x : {b.caster_offset_m, -b.caster_offset_m}) {
    for (double y : {half_track * 0.8, -half_track * 0.8}) {
      const std::string name = fmt::format("robot_caster_{}{}", x > 0 ? "front" : "rear", y > 0 ? "_left" : "_right");
      w += fmt::format("      <body name=\"{}_body\" pos=\"{:.4f} {:.4f} {:.4f}\">\n", name, x, y, b.caster_radius_m);
      w += fmt::format(
          "        <joint name=\"{}_spring\" type=\"slide\" axis=\"0 0 1\" stiffness=\"{:.1f}\" springref=\"{:.5f}\" "
          "damping=\"{:.1f}\" limited=\"true\" range=\"{:.5f} {:.5f}\"/>\n",
          name, k, -squeeze, damping, -squeeze, kTravel);
      w += fmt::format(
          "        <geom name=\"{}\" type=\"sphere\" size=\"{:.4f}\" mass=\"{:.2f}\" condim=\"1\" priority=\"1\" group=\"{}\" "
          "rgba=\"0.1 0.1 0.1 1\" {}/>\n",
          name, b.caster_radius_m, kCasterMass, kRobotGeomGroup, kCollide);
      w += "      </body>\n";
    }
  }
  return w;
}

}  // namespace

worlds::MjcfAdditions RobotMjcf(const robot::RobotSpec& spec, const Rigid3d& map_from_base) {
  const robot::BaseSpec& b = spec.base;
  worlds::MjcfAdditions out;
  std::string& w = out.worldbody;
  const double wheel_mass = 4.0;
  const double r = b.wheel_radius_m;
  // The base frame sits on the ground under the measured wheels' axle; the body starts 1 cm up.
  const Eigen::Vector3d start = map_from_base.translation() + Eigen::Vector3d(0, 0, 0.01);
  w += fmt::format("    <body name=\"robot\" pos=\"{}\" quat=\"{}\">\n", V(start), Q(map_from_base.rotation()));
  w += "      <freejoint name=\"robot_root\"/>\n";
  const bool tricycle = b.kinematics == "tricycle";
  const int wheels = tricycle ? 3 : 2;
  const double chassis_mass = std::max(1.0, b.mass_kg - wheels * wheel_mass);
  // Chassis: centred over the base frame (chair) or between the axles (trike), low centre of mass.
  const double cx = tricycle ? b.wheelbase_m / 2 : 0.0;
  const double chassis_h = std::min(0.35, b.height_m / 2);
  w += fmt::format(
      "      <geom name=\"robot_chassis\" type=\"box\" size=\"{:.4f} {:.4f} {:.4f}\" pos=\"{:.4f} 0 {:.4f}\" mass=\"{:.3f}\" "
      "group=\"{}\" rgba=\"0.15 0.3 0.6 1\" {}/>\n",
      b.length_m / 2 * 0.9, b.width_m / 2 * 0.8, chassis_h / 2, cx, r + 0.05 + chassis_h / 2, chassis_mass, kRobotGeomGroup, kVisual);
  // A seat back / mast so the robot reads well in pictures (no mass, no contact).
  w += fmt::format(
      "      <geom name=\"robot_upper\" type=\"box\" size=\"{:.4f} {:.4f} {:.4f}\" pos=\"{:.4f} 0 {:.4f}\" mass=\"0\" "
      "group=\"{}\" rgba=\"0.2 0.2 0.22 1\" {}/>\n",
      b.length_m * 0.12, b.width_m / 2 * 0.75, (b.height_m - r - 0.05 - chassis_h) / 2, cx - b.length_m * 0.25,
      (b.height_m + r + 0.05 + chassis_h) / 2, kRobotGeomGroup, kVisual);

  const double half_track = b.track_width_m / 2;
  if (!tricycle) {
    w += Wheel("robot_left_wheel", {0, half_track, r}, r, wheel_mass, b.tire_friction, "      ");
    w += Wheel("robot_right_wheel", {0, -half_track, r}, r, wheel_mass, b.tire_friction, "      ");
    w += Casters(b);
  } else {
    w += Wheel("robot_rear_left_wheel", {0, half_track, r}, r, wheel_mass, b.tire_friction, "      ");
    w += Wheel("robot_rear_right_wheel", {0, -half_track, r}, r, wheel_mass, b.tire_friction, "      ");
    const double rf = b.front_wheel_radius_m;
    w += fmt::format("      <body name=\"robot_fork\" pos=\"{:.4f} 0 {:.4f}\">\n", b.wheelbase_m, rf);
    w += fmt::format("        <joint name=\"robot_steer\" type=\"hinge\" axis=\"0 0 1\" range=\"{:.4f} {:.4f}\" limited=\"true\" armature=\"0.05\" damping=\"2\"/>\n",
                     -b.max_steer_rad, b.max_steer_rad);
    w += fmt::format("        <geom name=\"robot_fork_look\" type=\"capsule\" size=\"0.025 0.2\" pos=\"0 0 0.2\" mass=\"1\" group=\"{}\" rgba=\"0.6 0.6 0.6 1\" {}/>\n",
                     kRobotGeomGroup, kVisual);
    w += Wheel("robot_front_wheel", {0, 0, 0}, rf, wheel_mass, b.tire_friction, "        ");
    w += "      </body>\n";
  }
  for (const auto& l : spec.lidars) w += Site(l.name, l.mount);
  for (const auto& c : spec.tof_cameras) w += Site(c.name, c.mount);
  for (size_t i = 0; i < spec.imus.size(); ++i) w += Site(robot::ImuChannel(i), spec.imus[i].mount);
  for (size_t i = 0; i < spec.gps.size(); ++i) w += Site(robot::GpsChannel(i), spec.gps[i].mount);
  w += "    </body>\n";

  // Motors: velocity servos with a torque limit, so steep grades slow the robot and wheels can
  // slip (the chair's controller adds its hold term to the speed target, motion_control.h).
  std::string& s = out.sections;
  s += "  <actuator>\n";
  const double kv = 30.0;
  if (!tricycle) {
    for (const char* side : {"left", "right"}) {
      s += fmt::format("    <velocity name=\"{0}_motor\" joint=\"robot_{0}_wheel\" kv=\"{1}\" forcelimited=\"true\" forcerange=\"{2:.3f} {3:.3f}\"/>\n",
                       side, kv, -b.wheel_torque_limit_nm, b.wheel_torque_limit_nm);
    }
  } else {
    s += fmt::format("    <position name=\"steer_servo\" joint=\"robot_steer\" kp=\"200\" ctrllimited=\"true\" ctrlrange=\"{:.4f} {:.4f}\"/>\n",
                     -b.max_steer_rad, b.max_steer_rad);
    s += fmt::format("    <velocity name=\"front_motor\" joint=\"robot_front_wheel\" kv=\"{}\" forcelimited=\"true\" forcerange=\"{:.3f} {:.3f}\"/>\n",
                     kv, -b.wheel_torque_limit_nm, b.wheel_torque_limit_nm);
  }
  s += "  </actuator>\n";
  return out;
}

}  // namespace sws::sim
