// LogReader: reads a finished .swslog file (schema: docs/log-format.md), one stream at a time or
// several merged in time order, which is what replay needs.
//
//   LogReader log("out/run.swslog");
//   for (const msgs::LaserScan& s : log.Read<msgs::LaserScan>("lidar_front")) ...
//   LogCursor replay = log.Merge({"lidar_front", "imu", "wheel_ticks"});
//   while (std::optional<LogRecord> r = replay.Next()) Dispatch(r->stream->name, r->message);
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "stack/io/recording.h"

namespace sws::io {

// A .swslog as a Recording (recording.h: streams, metadata, cursors, Read).
class LogReader : public Recording {
 public:
  // Opens a finished log read-only. Throws InputError, naming the file, when it is missing, not
  // an SQLite file, has no metadata table (not a log, or an unfinished one), has a schema_version
  // this build cannot read, or lacks the streams table or a stream's table.
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader() override;
  LogReader(LogReader&&) noexcept;
  LogReader& operator=(LogReader&&) noexcept;

  const std::filesystem::path& path() const;
  int schema_version() const;

  std::string name() const override { return path().string(); }
  const std::map<std::string, std::string>& metadata() const override;
  const std::vector<StreamInfo>& streams() const override;
  LogCursor Merge(const std::vector<std::string>& streams, const TimeRange& range = {}) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sws::io
