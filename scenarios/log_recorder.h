// Writes everything a simulated robot emits into a run log: one stream per sensor channel (the
// channel names of the drivers), the ground truth and the velocity commands, with the robot's
// sensor configurations in the log's metadata.
#pragma once

#include "robot/robot_spec.h"
#include "sim/sensors/sensor_sink.h"
#include "stack/io/swslog_writer.h"

namespace sws::scenarios {

class LogRecorder final : public sim::SensorSink {
 public:
  // Declares the streams `robot` produces in `log`.
  LogRecorder(io::LogWriter& log, const robot::RobotSpec& robot);

  void Emit(const std::string& channel, const msgs::LaserScan& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::DepthImage& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::WheelTicks& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::Imu& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::GpsFix& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::ServoAngle& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::PoseStamped& m) override { log_.Write(channel, m); }
  void Emit(const std::string& channel, const msgs::VelocityCommand& m) override { log_.Write(channel, m); }

 private:
  io::LogWriter& log_;
};

// The robot's sensor configurations as JSON, by stream name (for the log's metadata).
nlohmann::ordered_json SensorConfigs(const robot::RobotSpec& robot);

}  // namespace sws::scenarios
