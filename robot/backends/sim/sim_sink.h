// The sim backend's SensorSink: one queue per channel, read through the driver interfaces.
#pragma once

#include <map>
#include <memory>

#include "robot/drivers/queued_source.h"
#include "robot/robot_spec.h"
#include "sim/sensors/sensor_sink.h"

namespace sws::robot {

struct QueueSink final : sim::SensorSink {
  explicit QueueSink(const RobotSpec& robot);

  void Emit(const std::string& channel, const msgs::LaserScan& m) override;
  void Emit(const std::string& channel, const msgs::DepthImage& m) override;
  void Emit(const std::string& channel, const msgs::WheelTicks& m) override;
  void Emit(const std::string& channel, const msgs::Imu& m) override;
  void Emit(const std::string& channel, const msgs::GpsFix& m) override;
  void Emit(const std::string& channel, const msgs::ServoAngle& m) override;
  void Emit(const std::string& channel, const msgs::PoseStamped& m) override;
  void Emit(const std::string& channel, const msgs::VelocityCommand& m) override;

  std::map<std::string, QueuedSource<msgs::LaserScan>> lasers;
  std::map<std::string, QueuedSource<msgs::DepthImage>> depth;
  QueuedSource<msgs::WheelTicks> wheel_ticks{"wheel_ticks"};
  std::unique_ptr<QueuedSource<msgs::Imu>> imu;
  std::unique_ptr<QueuedSource<msgs::GpsFix>> gps;
  std::unique_ptr<QueuedSource<msgs::ServoAngle>> servo;
  QueuedSource<msgs::PoseStamped> ground_truth{"ground_truth"};
  sim::SensorSink* tap = nullptr;  // also receives every message
  bool queueing = true;            // false: only the tap gets messages (recording)
};

}  // namespace sws::robot
