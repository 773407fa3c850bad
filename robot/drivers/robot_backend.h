// A robot backend: the devices of one robot behind the driver interfaces, plus a clock. The sim
// backend advances physics to the requested time; a replay backend releases logged messages up to
// it; a hardware backend waits for the wall clock. Device lookups return nullptr for a channel
// the robot does not have.
#pragma once

#include <string>
#include <vector>

#include "robot/drivers/message_source.h"

namespace sws::robot {

class RobotBackend {
 public:
  virtual ~RobotBackend() = default;
  virtual std::string name() const = 0;  // "sim", "replay", "hw"
  virtual Time Now() const = 0;
  // Runs until `until` (no-op when already past it); messages produced meanwhile become readable.
  virtual void AdvanceTo(Time until) = 0;

  virtual std::vector<std::string> LaserChannels() const = 0;
  virtual std::vector<std::string> DepthChannels() const = 0;
  virtual LaserScanner* Laser(const std::string& channel) = 0;
  virtual DepthCamera* Depth(const std::string& channel) = 0;
  virtual WheelEncoders* Encoders() = 0;
  virtual InertialUnit* Imu() = 0;
  virtual GpsReceiver* Gps() = 0;
  virtual Servo* NoddingServo() = 0;
  virtual BaseController* Base() = 0;
};

}  // namespace sws::robot
