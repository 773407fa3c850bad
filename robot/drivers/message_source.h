// Driver interfaces: one per device kind, the same for every backend (sim, replay, hardware), so
// the stack above cannot tell which it has. A device is a source of timestamped messages on a
// named channel; the base takes velocity commands.
#pragma once

#include <optional>
#include <string>

#include "stack/msgs/depth_image.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/servo_angle.h"
#include "stack/msgs/velocity_command.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::robot {

template <class Message>
class MessageSource {
 public:
  virtual ~MessageSource() = default;
  // The channel name: the same on every backend ("lidar_nodding", "wheel_ticks", "imu", ...).
  virtual const std::string& channel() const = 0;
  // The oldest message not read yet, or nullopt when none has arrived. Never blocks. Messages
  // come in non-decreasing time order.
  virtual std::optional<Message> Next() = 0;
};

using LaserScanner = MessageSource<msgs::LaserScan>;
using DepthCamera = MessageSource<msgs::DepthImage>;
using WheelEncoders = MessageSource<msgs::WheelTicks>;
using InertialUnit = MessageSource<msgs::Imu>;
using GpsReceiver = MessageSource<msgs::GpsFix>;
using Servo = MessageSource<msgs::ServoAngle>;
using PoseSource = MessageSource<msgs::PoseStamped>;  // ground truth (sim) or a tracker

// The motion control module: takes (v, w) commands.
class BaseController {
 public:
  virtual ~BaseController() = default;
  virtual void Send(const msgs::VelocityCommand& command) = 0;
};

}  // namespace sws::robot
