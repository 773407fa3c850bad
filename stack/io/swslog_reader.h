// LogReader: reads a finished .swslog file (schema: docs/log-format.md), one stream at a time or
// several merged in time order, which is what replay needs.
//
//   LogReader log("out/run.swslog");
//   for (const msgs::LaserScan& s : log.Read<msgs::LaserScan>("lidar_front")) ...
//   LogCursor replay = log.Merge({"lidar_front", "imu", "wheel_ticks"});
//   while (std::optional<LogRecord> r = replay.Next()) Dispatch(r->stream->name, r->message);
#pragma once

#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stack/common/time.h"
#include "stack/io/swslog.h"

namespace sws::io {

// One row of the `streams` table.
struct StreamInfo {
  std::string name;                 // stream (= table) name
  std::string type_name;            // as stored, e.g. "LaserScan"
  std::optional<MessageType> type;  // nullopt: a type newer than this build (listed, not readable)
  std::string frame_id;
  std::string child_frame_id;  // PoseStamped only
  int64_t count = 0;
  Time first;  // stamp of the first message (meaningless when count == 0)
  Time last;

  Duration duration() const { return count > 0 ? last - first : Duration(); }
  // Mean rate: (count - 1) / duration; 0 with fewer than two messages or zero duration.
  double rate_hz() const;
};

// A message with the stream it came from and its 0-based sequence number in that stream.
struct LogRecord {
  const StreamInfo* stream = nullptr;
  int64_t seq = 0;
  LogMessage message;
  Time stamp() const { return StampOf(message); }
};

// Time interval [begin, end) for reads; the default is everything.
struct TimeRange {
  Time begin = Time::FromNanoseconds(std::numeric_limits<int64_t>::min());
  Time end = Time::FromNanoseconds(std::numeric_limits<int64_t>::max());
};

// A forward pass over one or more streams in time order. Messages with equal stamps come in the
// order the streams were named, and within a stream in sequence order. Must not outlive the
// LogReader that made it. Move-only.
class LogCursor {
 public:
  LogCursor();
  ~LogCursor();
  LogCursor(LogCursor&&) noexcept;
  LogCursor& operator=(LogCursor&&) noexcept;

  // The next message, or nullopt at the end. Throws InputError for a corrupt row.
  std::optional<LogRecord> Next();

  struct Impl;

 private:
  explicit LogCursor(std::unique_ptr<Impl> impl);
  friend class LogReader;
  std::unique_ptr<Impl> impl_;
};

class LogReader {
 public:
  // Opens a finished log read-only. Throws InputError, naming the file, when it is missing, not
  // an SQLite file, has no metadata table (not a log, or an unfinished one), has a schema_version
  // this build cannot read, or lacks the streams table or a stream's table.
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader();
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;

  const std::filesystem::path& path() const;
  int schema_version() const;
  // Every metadata key and its text value (sensor_configs is JSON text).
  const std::map<std::string, std::string>& metadata() const;
  // The value of a metadata key, or nullopt.
  std::optional<std::string> Metadata(std::string_view key) const;

  // All streams, sorted by name.
  const std::vector<StreamInfo>& streams() const;
  const StreamInfo* FindStream(std::string_view name) const;
  // Throws InputError naming the file and the stream and listing the streams present.
  const StreamInfo& Stream(std::string_view name) const;
  // Earliest first and latest last stamp over all non-empty streams (zero when there are none).
  Time start_time() const;
  Time end_time() const;
  Duration duration() const { return end_time() - start_time(); }

  // All messages of one stream, in time order. Throws InputError when the stream is absent or
  // holds another type.
  template <class T>
  std::vector<T> Read(std::string_view stream, const TimeRange& range = {}) const;
  // One stream as a cursor.
  LogCursor Iterate(std::string_view stream, const TimeRange& range = {}) const;
  // Several streams merged in time order (ties: in the order given).
  LogCursor Merge(const std::vector<std::string>& streams, const TimeRange& range = {}) const;
  // Every stream of a readable type, merged (ties: by stream name).
  LogCursor MergeAll(const TimeRange& range = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template std::vector<msgs::LaserScan> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::PointCloud> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::DepthImage> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::WheelTicks> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::Imu> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::GpsFix> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::ServoAngle> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::VelocityCommand> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::PoseStamped> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::SpeedSteering> LogReader::Read(std::string_view, const TimeRange&) const;
extern template std::vector<msgs::PoleDetections> LogReader::Read(std::string_view, const TimeRange&) const;

}  // namespace sws::io
