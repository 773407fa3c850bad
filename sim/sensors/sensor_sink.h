// Where sensor messages go: the log recorder, the sim backend's driver queues, a test. One
// overload per message type; `channel` is the stream name (a sensor's name, "imu", "gps", ...).
#pragma once

#include <string>

#include "stack/msgs/depth_image.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/servo_angle.h"
#include "stack/msgs/velocity_command.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::sim {

class SensorSink {
 public:
  virtual ~SensorSink() = default;
  virtual void Emit(const std::string& channel, const msgs::LaserScan& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::DepthImage& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::WheelTicks& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::Imu& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::GpsFix& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::ServoAngle& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::PoseStamped& m) = 0;
  virtual void Emit(const std::string& channel, const msgs::VelocityCommand& m) = 0;
};

}  // namespace sws::sim
