// The chair's odometry (paper section 5.1): distance from the drive-wheel encoders, heading
// change by gyrodometry (Borenstein and Feng 1996): the encoders' turn rate, which is exact while
// both wheels roll, except while it disagrees with the gyro's by more than slip_threshold_radps
// (a wheel slipping on a curb lip, spinning at a sharp turn, bouncing over a curb edge), when the
// gyro's rate is used. The gyro's bias is re-estimated whenever the encoders say the chair stands
// still, and slowly, while it drives straight without slip, from the gyro's difference to the
// encoders' turn rate; and the track the encoders' turn rate assumes is learnt from the gyro
// while turning (worn tyres, caster scrub: the effective track is not the drawing's). Without
// gyro readings over a step, the encoders' own turn is used.
// On a grade the encoders measure the distance along the slope, and the map is flat: the
// distance is projected by the cosine of the grade, which the accelerometer's forward specific
// force gives (less the encoders' own acceleration; an 8.5 % grade makes 0.36 % of the distance).
// Output per encoder reading: the step's (v, omega) for the particle filter's motion model,
// whether a wheel slipped (its distance is then suspect, too), and the integrated odometric pose.
#pragma once

#include <deque>
#include <optional>

#include "stack/common/config.h"
#include "stack/common/rigid_transform.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::localization {

struct WheelGyroOdometryConfig {
  double wheel_radius_m = 0.17;   // robot/wheelchair.yaml
  double track_width_m = 0.56;
  bool use_gyro = true;
  // Encoder and gyro turn rates further apart than this: a wheel slips (noise: under 0.01).
  double slip_threshold_radps = 0.05;
  // A disagreement with one encoder at zero while the other moved this far in the step: that
  // encoder is stuck; the other and the gyro give the speed (0: off).
  double stuck_encoder_min_m = 0.005;
  double stationary_s = 0.5;   // no tick for this long: standing still, the gyro reads its bias
  // The bias is the mean of the gyro's readings while standing, over at most this many of them
  // (older ones are forgotten in proportion, so a drifting bias is followed).
  int bias_memory_samples = 3000;
  // While driving with the encoders' turn rate under straight_max_turn_radps, the bias follows
  // (gyro - encoder rate) with this time constant; 0: off.
  double moving_bias_time_constant_s = 30.0;
  double straight_max_turn_radps = 0.05;
  // While turning faster than track_min_turn_radps without slip, the effective track follows
  // the encoder / gyro turn-rate ratio with this time constant (of turning time); 0: off.
  double track_time_constant_s = 5.0;
  double track_min_turn_radps = 0.05;
  // The grade's sine, (forward specific force - encoder acceleration) / g, follows with this
  // time constant (s; the chair's bumps and starts average out); 0: no projection.
  double grade_time_constant_s = 1.0;

  template <class A>
  void Visit(A& a) {
    a("wheel_radius_m", wheel_radius_m, {0.01, 5.0});
    a("track_width_m", track_width_m, {0.05, 10.0});
    a("use_gyro", use_gyro);
    a("slip_threshold_radps", slip_threshold_radps, {0.0, 100.0});
    a("stuck_encoder_min_m", stuck_encoder_min_m, {0.0, 10.0});
    a("stationary_s", stationary_s, {0.0, 100.0});
    a("bias_memory_samples", bias_memory_samples, {1, 100000000});
    a("moving_bias_time_constant_s", moving_bias_time_constant_s, {0.0, 1e6});
    a("straight_max_turn_radps", straight_max_turn_radps, {0.0, 10.0});
    a("track_time_constant_s", track_time_constant_s, {0.0, 1e6});
    a("track_min_turn_radps", track_min_turn_radps, {0.0, 10.0});
    a("grade_time_constant_s", grade_time_constant_s, {0.0, 1e6});
  }
};

struct OdometryStep {
  Time from, to;
  double v_mps = 0.0, omega_radps = 0.0;
  bool gyro = false;      // omega from the gyro (a slip), not the encoders
  bool slipping = false;  // a wheel slipped: the distance, too, is suspect
};

class WheelGyroOdometry {
 public:
  explicit WheelGyroOdometry(const WheelGyroOdometryConfig& config = {}) : config_(config) {}

  // IMU readings in time order: the yaw rate about the base's z (the IMU is mounted level) and
  // the forward specific force (a reading whose specific force is under half of g has no
  // accelerometer, and gives no grade).
  void AddImu(const msgs::Imu& imu);
  // The step since the previous reading (none for the first).
  std::optional<OdometryStep> AddTicks(const msgs::WheelTicks& ticks);

  const Rigid2d& pose() const { return pose_; }  // odom_from_base
  double gyro_bias_radps() const { return bias_; }
  double track_scale() const { return track_scale_; }  // effective / configured track width
  int64_t stuck_encoder_steps() const { return stuck_encoder_steps_; }  // steps bridged so far
  double grade_sine() const { return grade_sine_; }  // along the heading, uphill positive

 private:
  WheelGyroOdometryConfig config_;
  std::deque<std::pair<Time, double>> gyro_;     // yaw rates not yet used by a step
  std::deque<std::pair<Time, double>> forward_;  // forward specific forces (m/s^2) not yet used
  double grade_sine_ = 0.0;
  double last_speed_ = 0.0;
  std::optional<msgs::WheelTicks> last_;
  Time last_motion_;
  double bias_ = 0.0;
  double track_scale_ = 1.0;
  int64_t stuck_encoder_steps_ = 0;
  double standing_sum_ = 0.0, standing_count_ = 0.0;  // gyro readings while standing
  Rigid2d pose_;
};

}  // namespace sws::localization
