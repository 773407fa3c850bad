// RobotSpec: what a robot is (body, wheels, limits) and what it carries (each sensor's device
// parameters, mount pose, and the noise a simulated copy of it has). Loaded strictly from
// robot/*.yaml; the simulator builds the robot's MuJoCo bodies and sensor models from it, and a
// hardware backend reads the same device parameters.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "stack/common/config.h"

namespace sws::robot {

// A sensor's pose on the robot: base_link from sensor (m, rad; roll-pitch-yaw about x, y, z).
struct MountSpec {
  std::vector<double> xyz_m = {0, 0, 0};
  std::vector<double> rpy_rad = {0, 0, 0};

  template <class A>
  void Visit(A& a) {
    a("xyz_m", xyz_m, {-5.0, 5.0});
    a("rpy_rad", rpy_rad, {-7.0, 7.0});
  }
};

// The mobile base. Differential: two driven wheels on one axle, casters front and rear (the
// mid-wheel-drive chair). Tricycle: a steered front wheel, two rear wheels (the trike).
struct BaseSpec {
  std::string kinematics = "differential";  // or "tricycle"
  double length_m = 1.0;                    // footprint, along x
  double width_m = 0.64;                    // footprint, along y
  double height_m = 0.9;                    // body box height (for collision checks and pictures)
  double mass_kg = 190.0;
  double wheel_radius_m = 0.17;             // measured (encoder) wheels
  double track_width_m = 0.56;              // distance between the measured wheels
  double wheelbase_m = 0.0;                 // tricycle: rear axle to front wheel
  double front_wheel_radius_m = 0.0;        // tricycle
  double caster_radius_m = 0.075;           // differential: caster wheels
  double caster_offset_m = 0.4;             // differential: casters ahead of / behind the axle
  // Differential: the casters ride on springs (a mid-wheel-drive chair's suspension) so the drive
  // wheels keep their grip where the ground bends, as in the dip at the foot of a curb ramp.
  double caster_load_share = 0.3;           // of the weight, on the four casters on level ground
  double caster_stiffness_npm = 6000.0;     // per caster spring (N/m)
  double max_speed_mps = 1.2;
  double max_yaw_rate_radps = 1.0;
  double max_acceleration_mps2 = 0.8;
  double max_steer_rad = 0.6;               // tricycle
  double response_time_s = 0.2;             // motion control module's first-order lag
  double wheel_torque_limit_nm = 45.0;      // per driven wheel: limits climbing, allows slip
  double tire_friction = 0.9;

  template <class A>
  void Visit(A& a) {
    a("kinematics", kinematics, OneOf{{"differential", "tricycle"}});
    a("length_m", length_m, {0.2, 5.0});
    a("width_m", width_m, {0.2, 3.0});
    a("height_m", height_m, {0.2, 3.0});
    a("mass_kg", mass_kg, {1.0, 2000.0});
    a("wheel_radius_m", wheel_radius_m, {0.02, 1.0});
    a("track_width_m", track_width_m, {0.1, 3.0});
    a("wheelbase_m", wheelbase_m, {0.0, 5.0});
    a("front_wheel_radius_m", front_wheel_radius_m, {0.0, 1.0});
    a("caster_radius_m", caster_radius_m, {0.01, 0.5});
    a("caster_offset_m", caster_offset_m, {0.05, 2.0});
    a("caster_load_share", caster_load_share, {0.0, 0.9});
    a("caster_stiffness_npm", caster_stiffness_npm, {100.0, 1e6});
    a("max_speed_mps", max_speed_mps, {0.1, 10.0});
    a("max_yaw_rate_radps", max_yaw_rate_radps, {0.1, 10.0});
    a("max_acceleration_mps2", max_acceleration_mps2, {0.05, 10.0});
    a("max_steer_rad", max_steer_rad, {0.05, 1.5});
    a("response_time_s", response_time_s, {0.01, 5.0});
    a("wheel_torque_limit_nm", wheel_torque_limit_nm, {0.1, 1000.0});
    a("tire_friction", tire_friction, {0.05, 2.0});
  }
};

// A 2D scanning lidar (Hokuyo UTM-30LX, SICK LMS291).
struct LidarSpec {
  std::string name;           // channel name, e.g. "lidar_left"
  std::string model;          // device model, for the record
  MountSpec mount;
  int beams = 1081;
  double fov_rad = 4.712389;  // 270 deg
  double rate_hz = 40.0;
  double range_min_m = 0.1;
  double range_max_m = 30.0;
  double range_sigma_m = 0.01;
  double angle_jitter_rad = 0.0;
  double min_albedo = 0.05;     // below this albedo a return drops out with dropout_probability
  double dropout_probability = 0.5;
  bool nodding = false;         // mounted on the nodding servo (the chair's 3D Hokuyo)

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("model", model);
    a("mount", mount);
    a("beams", beams, {2, 10000});
    a("fov_rad", fov_rad, {0.01, 6.2832});
    a("rate_hz", rate_hz, {0.1, 1000.0});
    a("range_min_m", range_min_m, {0.0, 100.0});
    a("range_max_m", range_max_m, {0.1, 500.0});
    a("range_sigma_m", range_sigma_m, {0.0, 1.0});
    a("angle_jitter_rad", angle_jitter_rad, {0.0, 0.1});
    a("min_albedo", min_albedo, {0.0, 1.0});
    a("dropout_probability", dropout_probability, {0.0, 1.0});
    a("nodding", nodding);
  }
};

// The Dynamixel AX-12A that nods the chair's lidar between two set points.
struct ServoSpec {
  double lower_rad = -0.0872665;  // -5 deg
  double upper_rad = 0.0872665;   // +5 deg
  double max_speed_radps = 1.05;  // 10 deg in 0.167 s: 7.5 scans per sweep at 40 Hz (Fig. 10)
  double speed_jitter = 0.15;     // relative sweep-to-sweep speed variation (inertia, load)
  double dwell_s = 0.02;          // pause at each set point while the new goal is sent
  double rate_hz = 40.0;          // angle polling rate
  double angle_sigma_rad = 0.005;

  template <class A>
  void Visit(A& a) {
    a("lower_rad", lower_rad, {-1.0, 1.0});
    a("upper_rad", upper_rad, {-1.0, 1.0});
    a("max_speed_radps", max_speed_radps, {0.01, 20.0});
    a("speed_jitter", speed_jitter, {0.0, 1.0});
    a("dwell_s", dwell_s, {0.0, 1.0});
    a("rate_hz", rate_hz, {1.0, 1000.0});
    a("angle_sigma_rad", angle_sigma_rad, {0.0, 0.1});
  }
};

// A time-of-flight depth camera (IFM O3D200).
struct TofCameraSpec {
  std::string name;
  MountSpec mount;
  int width = 60;                 // columns (horizontal)
  int height = 48;                // rows
  double horizontal_fov_rad = 0.698132;  // 40 deg
  double vertical_fov_rad = 0.523599;    // 30 deg
  double rate_hz = 7.0;
  double range_max_m = 6.0;
  double range_sigma_m = 0.02;

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("mount", mount);
    a("width", width, {1, 2000});
    a("height", height, {1, 2000});
    a("horizontal_fov_rad", horizontal_fov_rad, {0.01, 3.0});
    a("vertical_fov_rad", vertical_fov_rad, {0.01, 3.0});
    a("rate_hz", rate_hz, {0.1, 200.0});
    a("range_max_m", range_max_m, {0.1, 100.0});
    a("range_sigma_m", range_sigma_m, {0.0, 1.0});
  }
};

struct EncoderSpec {
  int counts_per_revolution = 4096;  // quadrature cycles per revolution; ticks = 4 x
  double rate_hz = 50.0;

  template <class A>
  void Visit(A& a) {
    a("counts_per_revolution", counts_per_revolution, {1, 1000000});
    a("rate_hz", rate_hz, {1.0, 2000.0});
  }
};

struct ImuSpec {
  std::string model;
  MountSpec mount;
  double rate_hz = 100.0;
  double gyro_sigma_radps = 0.003;          // white noise per sample
  double gyro_bias_sigma_radps = 0.002;     // initial bias
  double gyro_bias_walk_radps_per_sqrt_s = 0.0002;
  double accel_sigma_mps2 = 0.05;
  bool reports_orientation = false;         // on-board attitude filter (3DM-GX3-45)
  double orientation_sigma_rad = 0.005;     // roll, pitch; yaw drifts with the gyro bias

  template <class A>
  void Visit(A& a) {
    a("model", model);
    a("mount", mount);
    a("rate_hz", rate_hz, {1.0, 2000.0});
    a("gyro_sigma_radps", gyro_sigma_radps, {0.0, 1.0});
    a("gyro_bias_sigma_radps", gyro_bias_sigma_radps, {0.0, 1.0});
    a("gyro_bias_walk_radps_per_sqrt_s", gyro_bias_walk_radps_per_sqrt_s, {0.0, 1.0});
    a("accel_sigma_mps2", accel_sigma_mps2, {0.0, 10.0});
    a("reports_orientation", reports_orientation);
    a("orientation_sigma_rad", orientation_sigma_rad, {0.0, 1.0});
  }
};

// GPS with multipath that grows near facades and under tree canopy (the paper's Fig. 2), errors
// correlated in time, and a reported covariance that is optimistic where multipath is worst.
struct GpsSpec {
  MountSpec mount;
  double rate_hz = 4.0;
  double open_sky_sigma_m = 1.0;        // horizontal error far from obstructions
  double facade_sigma_m = 4.0;          // added at a facade, falling off with distance
  double facade_range_m = 15.0;
  double canopy_sigma_m = 3.0;          // added under a tree crown
  double correlation_time_s = 20.0;     // first-order Gauss-Markov error process
  double reported_sigma_m = 1.5;        // what the receiver claims in open sky
  double reported_multipath_fraction = 0.25;  // share of the multipath error it admits to

  template <class A>
  void Visit(A& a) {
    a("mount", mount);
    a("rate_hz", rate_hz, {0.1, 100.0});
    a("open_sky_sigma_m", open_sky_sigma_m, {0.0, 100.0});
    a("facade_sigma_m", facade_sigma_m, {0.0, 100.0});
    a("facade_range_m", facade_range_m, {0.1, 200.0});
    a("canopy_sigma_m", canopy_sigma_m, {0.0, 100.0});
    a("correlation_time_s", correlation_time_s, {0.01, 3600.0});
    a("reported_sigma_m", reported_sigma_m, {0.01, 100.0});
    a("reported_multipath_fraction", reported_multipath_fraction, {0.0, 1.0});
  }
};

struct RobotSpec {
  std::string name;
  std::string description;
  BaseSpec base;
  EncoderSpec encoders;
  std::vector<ImuSpec> imus;
  std::vector<LidarSpec> lidars;
  ServoSpec servo;
  std::vector<TofCameraSpec> tof_cameras;
  std::vector<GpsSpec> gps;

  template <class A>
  void Visit(A& a) {
    a.Required("name", name);
    a("description", description);
    a.Required("base", base);
    a("encoders", encoders);
    a("imus", imus);
    a("lidars", lidars);
    a("servo", servo);
    a("tof_cameras", tof_cameras);
    a("gps", gps);
  }
};

// Channel (and mount site) names of the i-th IMU and GPS receiver: "imu", "imu1", ...; "gps", ...
inline std::string ImuChannel(size_t i) { return i == 0 ? "imu" : "imu" + std::to_string(i); }
inline std::string GpsChannel(size_t i) { return i == 0 ? "gps" : "gps" + std::to_string(i); }

// Loads a robot spec strictly; throws InputError naming file, line and key.
RobotSpec LoadRobotSpec(const std::filesystem::path& file);
// Resolves "wheelchair" / "trike" to robot/<name>.yaml under the source tree, or a path.
std::filesystem::path RobotSpecPath(const std::string& name_or_path);

}  // namespace sws::robot
