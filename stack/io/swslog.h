// The run log (.swslog): one SQLite file per run, one table per stream, int64 nanosecond times.
// Recording (simulation), replay and import of real datasets all read and write it through
// LogWriter and LogReader, so a real dataset and a simulated run go through the same code.
// The schema is documented, table by table and column by column, in docs/log-format.md.
//
// This header holds what writer and reader share: the message types a stream can carry.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <type_traits>
#include <variant>

#include "stack/common/time.h"
#include "stack/msgs/depth_image.h"
#include "stack/msgs/gps_fix.h"
#include "stack/msgs/imu.h"
#include "stack/msgs/laser_scan.h"
#include "stack/msgs/point_cloud.h"
#include "stack/msgs/pole_detections.h"
#include "stack/msgs/pose.h"
#include "stack/msgs/servo_angle.h"
#include "stack/msgs/speed_steering.h"
#include "stack/msgs/velocity_command.h"
#include "stack/msgs/wheel_ticks.h"

namespace sws::io {

// Version of the table layout this build writes, and the newest it reads.
inline constexpr int kLogSchemaVersion = 1;

// The message type of a stream; its name (MessageTypeName) is what the `streams` table stores.
enum class MessageType {
  kLaserScan,
  kPointCloud,
  kDepthImage,
  kWheelTicks,
  kImu,
  kGpsFix,
  kServoAngle,
  kVelocityCommand,
  kPoseStamped,
  kSpeedSteering,
  kPoleDetections,
};

// One message of any loggable type; the alternatives are in MessageType order.
using LogMessage = std::variant<msgs::LaserScan, msgs::PointCloud, msgs::DepthImage, msgs::WheelTicks, msgs::Imu,
                                msgs::GpsFix, msgs::ServoAngle, msgs::VelocityCommand, msgs::PoseStamped,
                                msgs::SpeedSteering, msgs::PoleDetections>;

// "LaserScan", "PointCloud", ... (the struct names in stack/msgs/).
std::string_view MessageTypeName(MessageType type);
// Inverse of MessageTypeName; nullopt for a name this build does not know.
std::optional<MessageType> ParseMessageType(std::string_view name);

inline MessageType TypeOf(const LogMessage& m) { return static_cast<MessageType>(m.index()); }
Time StampOf(const LogMessage& m);

namespace detail {
template <class T, size_t I = 0>
constexpr size_t LogMessageIndex() {
  static_assert(I < std::variant_size_v<LogMessage>, "not a loggable message type");
  if constexpr (std::is_same_v<T, std::variant_alternative_t<I, LogMessage>>) {
    return I;
  } else {
    return LogMessageIndex<T, I + 1>();
  }
}
}  // namespace detail

// The MessageType of a message struct: MessageTypeOf<msgs::Imu> == MessageType::kImu.
template <class T>
inline constexpr MessageType MessageTypeOf = static_cast<MessageType>(detail::LogMessageIndex<T>());

// True when a string is a valid stream name: [a-z][a-z0-9_]*, at most 63 characters, no "__",
// not an SQL keyword, and not one of the log's own tables (metadata, streams, sqlite_*). Stream
// names are the table names, so they can be typed unquoted in the sqlite3 shell.
bool IsValidStreamName(std::string_view name);

}  // namespace sws::io
