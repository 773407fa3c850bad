#include "robot/backends/sim/sim_sink.h"

#include "stack/common/error.h"

namespace sws::robot {

QueueSink::QueueSink(const RobotSpec& robot) {
  bool nodding = false;
  for (const LidarSpec& l : robot.lidars) {
    lasers.emplace(l.name, QueuedSource<msgs::LaserScan>(l.name));
    nodding = nodding || l.nodding;
  }
  for (const TofCameraSpec& c : robot.tof_cameras) depth.emplace(c.name, QueuedSource<msgs::DepthImage>(c.name));
  if (!robot.imus.empty()) imu = std::make_unique<QueuedSource<msgs::Imu>>(ImuChannel(0));
  if (!robot.gps.empty()) gps = std::make_unique<QueuedSource<msgs::GpsFix>>(GpsChannel(0));
  if (nodding) servo = std::make_unique<QueuedSource<msgs::ServoAngle>>("servo");
}

void QueueSink::Emit(const std::string& channel, const msgs::LaserScan& m) {
  if (queueing) {
    lasers.at(channel).Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::DepthImage& m) {
  if (queueing) {
    depth.at(channel).Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::WheelTicks& m) {
  if (queueing) {
    wheel_ticks.Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::Imu& m) {
  if (queueing) {
    if (imu && channel == imu->channel()) imu->Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::GpsFix& m) {
  if (queueing) {
    if (gps && channel == gps->channel()) gps->Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::ServoAngle& m) {
  SWS_CHECK(servo != nullptr, "servo message from a robot without a nodding lidar");
  if (queueing) {
    servo->Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::PoseStamped& m) {
  if (queueing) {
    ground_truth.Push(m);
  }
  if (tap) tap->Emit(channel, m);
}
void QueueSink::Emit(const std::string& channel, const msgs::VelocityCommand& m) {
  if (tap) tap->Emit(channel, m);
}

}  // namespace sws::robot
