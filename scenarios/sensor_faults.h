// Sensor faults injected into a recorded chair log as the localization reads it (a scenario's
// `localization.config.faults`, or `sws localize --config`): each acts on one stream over a time
// window, in seconds from the log's start, so one recorded drive can be localized with and
// without a fault.
//   lidar_blackout  the nodding lidar's scans are lost (a failed sensor, a cable, sun glare)
//   gyro_bias       value_radps is added to the gyro's yaw rate (a bias step the odometry must follow)
//   encoder_stuck   the left encoder's count freezes, and the counts are lost when it resumes
#pragma once

#include <string>
#include <vector>

#include "stack/common/config.h"
#include "stack/common/time.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::scenarios {

struct SensorFault {
  std::string kind = "lidar_blackout";
  double from_s = 0.0;
  double to_s = 0.0;
  double value_radps = 0.0;  // gyro_bias

  template <class A>
  void Visit(A& a) {
    a("kind", kind, OneOf{{"lidar_blackout", "gyro_bias", "encoder_stuck"}});
    a("from_s", from_s, {0.0, 1e7});
    a("to_s", to_s, {0.0, 1e7});
    a("value_radps", value_radps, {-10.0, 10.0});
  }
};

// Applies faults to the messages of one log, in time order.
class SensorFaults {
 public:
  // Throws InputError naming the fault (its index in `faults`) whose window is empty.
  SensorFaults(std::vector<SensorFault> faults, Time log_start);

  // Whether this scan survives.
  bool Keep(const msgs::LaserScan& scan) const;
  void Apply(msgs::Imu& imu) const;
  // Call with every ticks message in order: the stuck encoder's lost counts carry on after it.
  void Apply(msgs::WheelTicks& ticks);

 private:
  bool Active(const std::string& kind, Time t, double* value = nullptr) const;

  std::vector<SensorFault> faults_;
  Time log_start_;
  bool left_stuck_ = false;
  int64_t left_stuck_at_ = 0;  // the raw count when it stuck
  int64_t left_lost_ = 0;      // counts lost in finished windows
};

}  // namespace sws::scenarios
