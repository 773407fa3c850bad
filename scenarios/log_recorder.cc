#include "scenarios/log_recorder.h"

namespace sws::scenarios {

using io::MessageType;

LogRecorder::LogRecorder(io::LogWriter& log, const robot::RobotSpec& robot) : log_(log) {
  for (const robot::LidarSpec& l : robot.lidars) log.AddStream(l.name, MessageType::kLaserScan, l.name);
  for (const robot::TofCameraSpec& c : robot.tof_cameras) log.AddStream(c.name, MessageType::kDepthImage, c.name);
  log.AddStream("wheel_ticks", MessageType::kWheelTicks, "base_link");
  for (size_t i = 0; i < robot.imus.size(); ++i) log.AddStream(robot::ImuChannel(i), MessageType::kImu, robot::ImuChannel(i));
  for (size_t i = 0; i < robot.gps.size(); ++i) log.AddStream(robot::GpsChannel(i), MessageType::kGpsFix, robot::GpsChannel(i));
  bool nodding = false;
  for (const robot::LidarSpec& l : robot.lidars) nodding = nodding || l.nodding;
  if (nodding) log.AddStream("servo", MessageType::kServoAngle, "servo");
  log.AddStream("ground_truth", MessageType::kPoseStamped, "map", "base_link");
  log.AddStream("cmd_vel", MessageType::kVelocityCommand, "base_link");
}

nlohmann::ordered_json SensorConfigs(const robot::RobotSpec& robot) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& l : robot.lidars) out[l.name] = JsonArchive::ToJson(l);
  for (const auto& c : robot.tof_cameras) out[c.name] = JsonArchive::ToJson(c);
  out["wheel_ticks"] = JsonArchive::ToJson(robot.encoders);
  for (size_t i = 0; i < robot.imus.size(); ++i) out[robot::ImuChannel(i)] = JsonArchive::ToJson(robot.imus[i]);
  for (size_t i = 0; i < robot.gps.size(); ++i) out[robot::GpsChannel(i)] = JsonArchive::ToJson(robot.gps[i]);
  out["servo"] = JsonArchive::ToJson(robot.servo);
  out["base"] = JsonArchive::ToJson(robot.base);
  return out;
}

}  // namespace sws::scenarios
