// The description of a range-bearing robot (docs/range-bearing.md): its landmark sensor (noise,
// range limits, field of view, where it sits on the robot) and its odometry's error model (a
// scale error of the reported speed and turn rate, a turn-rate bias, and noise that grows with
// speed and turn rate). `sws import range-bearing --robot` stores it in the log, `sws calibrate`
// fits it from a log with ground truth, and `sws localize` configures the filter from it.
#pragma once

#include <string>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/localization/pole_particle_filter.h"

namespace sws::localization {

struct LandmarkSensorModel {
  double range_sigma_m = 0.1;
  double bearing_sigma_rad = 0.05;
  double min_range_m = 0.0;  // sightings nearer or farther than these are not made
  double max_range_m = 30.0;
  double field_of_view_rad = 6.2832;  // centred on the sensor's x axis
  double mount_x_m = 0.0;  // the sensor's pose on the robot (base_from_sensor)
  double mount_y_m = 0.0;
  double mount_yaw_rad = 0.0;

  Rigid2d BaseFromSensor() const { return Rigid2d({mount_x_m, mount_y_m}, mount_yaw_rad); }

  template <class A>
  void Visit(A& a) {
    a("range_sigma_m", range_sigma_m, {1e-4, 100.0});
    a("bearing_sigma_rad", bearing_sigma_rad, {1e-5, 3.2});
    a("min_range_m", min_range_m, {0.0, 1e4});
    a("max_range_m", max_range_m, {0.01, 1e4});
    a("field_of_view_rad", field_of_view_rad, {0.01, 6.2832});
    a("mount_x_m", mount_x_m, {-100.0, 100.0});
    a("mount_y_m", mount_y_m, {-100.0, 100.0});
    a("mount_yaw_rad", mount_yaw_rad, {-3.2, 3.2});
  }
};

// The odometry's reported (v, w), corrected: v' = v_scale v, w' = w_scale w + w_bias; then the
// velocity motion model's noise on (v', w') (a1..a4, variances per (m/s)^2 and (rad/s)^2 over
// one odometry period).
struct OdometryErrorModel {
  double v_scale = 1.0;
  double w_scale = 1.0;
  double w_bias_radps = 0.0;
  VelocityMotionModelConfig noise;

  double Speed(double v_mps) const { return v_scale * v_mps; }
  double TurnRate(double w_radps) const { return w_scale * w_radps + w_bias_radps; }

  template <class A>
  void Visit(A& a) {
    a("v_scale", v_scale, {0.1, 10.0});
    a("w_scale", w_scale, {0.1, 10.0});
    a("w_bias_radps", w_bias_radps, {-10.0, 10.0});
    a("noise", noise);
  }
};

struct RangeBearingRobot {
  LandmarkSensorModel sensor;
  OdometryErrorModel odometry;
  std::string source = "defaults";  // what the values are: defaults, a file, or sws calibrate's fit

  template <class A>
  void Visit(A& a) {
    a("sensor", sensor);
    a("odometry", odometry);
    a("source", source);
  }
};

// The particle filter's configuration for the robot: its measurement noise, its motion noise, and
// what it can see (range and field of view, for association and for the health's expectations).
PoleParticleFilterConfig FilterConfigFor(const RangeBearingRobot& robot, PoleParticleFilterConfig base);

// The particle filter for a range-bearing robot, before FilterConfigFor: its motion model is the
// odometry's fitted noise, not the paper's exaggeration, so the particles barely part between
// sightings. FastSLAM 2.0's proposal (draw each pose with the sightings), 500 particles and
// kernel shrinkage at resampling (h 0.5) keep the set as wide as the posterior. On the synthetic
// arena's tuning datasets (1-3, five robots each) the worst root-mean-square error against the
// textbook EKF's with the same description: the paper's filter (60 particles, motion proposal)
// 1.66 times, with the observations proposal 1.48, with 500 particles too 1.16, and with the
// kernel 1.08 (docs/range-bearing.md).
PoleParticleFilterConfig RangeBearingFilterDefaults();

}  // namespace sws::localization
