// What `sws log info RUN.swslog` prints: per stream its type, frame, message count, mean rate,
// first and last time; the log's duration, file size and metadata. Text for people and a JSON
// object for scripts, both built here so the command line only prints them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stack/io/swslog_reader.h"

namespace sws::io {

struct LogSummary {
  std::filesystem::path path;
  uintmax_t file_size_bytes = 0;
  int schema_version = 0;
  std::map<std::string, std::string> metadata;
  std::vector<StreamInfo> streams;  // sorted by name
  Time start;
  Time end;
  Duration duration() const { return end - start; }
  int64_t message_count() const;
};

LogSummary SummarizeLog(const LogReader& log);
// Opens the file first; throws InputError as LogReader does.
LogSummary SummarizeLog(const std::filesystem::path& path);

// A human-readable, aligned table (ends with a newline).
std::string FormatLogSummary(const LogSummary& summary);
// {"file", "file_size_bytes", "schema_version", "start_s", "end_s", "duration_s", "start_ns",
//  "end_ns", "message_count",
//  "metadata": {...; sensor_configs parsed as JSON}, "streams": [{"name", "type", "frame_id",
//  "child_frame_id", "count", "rate_hz", "first_s", "last_s", "first_ns", "last_ns",
//  "duration_s"}, ...]}. Keys are documented in docs/log-format.md.
nlohmann::ordered_json LogSummaryJson(const LogSummary& summary);

}  // namespace sws::io
