#include "stack/io/swslog_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <system_error>

namespace sws::io {

namespace {

using Json = nlohmann::ordered_json;

std::string HumanBytes(uintmax_t bytes) {
  const double b = static_cast<double>(bytes);
  if (b >= 1e9) return fmt::format("{:.2f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.1f} MB", b / 1e6);
  if (b >= 1e3) return fmt::format("{:.1f} kB", b / 1e3);
  return fmt::format("{} B", bytes);
}

std::string Seconds(Time t) { return fmt::format("{:.3f}", t.seconds()); }

std::string FrameText(const StreamInfo& s) {
  return s.child_frame_id.empty() ? s.frame_id : s.frame_id + " -> " + s.child_frame_id;
}

// A metadata value on one line: JSON objects by their keys, long text cut.
std::string MetadataText(const std::string& key, const std::string& value) {
  if (key == "sensor_configs") {
    const Json j = Json::parse(value, nullptr, false);
    if (j.is_object()) {
      std::string keys;
      for (const auto& [k, v] : j.items()) keys += fmt::format("{}{}", keys.empty() ? "" : ", ", k);
      return fmt::format("JSON, {} bytes{}{}", value.size(), keys.empty() ? "" : ": ", keys);
    }
  }
  std::string line = value;
  std::replace(line.begin(), line.end(), '\n', ' ');
  if (line.size() > 100) line = fmt::format("{}...", std::string_view(line).substr(0, 97));
  return line;
}

}  // namespace

int64_t LogSummary::message_count() const {
  int64_t n = 0;
  for (const StreamInfo& s : streams) n += s.count;
  return n;
}

LogSummary SummarizeLog(const LogReader& log) {
  LogSummary s;
  s.path = log.path();
  std::error_code ec;
  s.file_size_bytes = std::filesystem::file_size(log.path(), ec);
  if (ec) s.file_size_bytes = 0;
  s.schema_version = log.schema_version();
  s.metadata = log.metadata();
  s.streams = log.streams();
  s.start = log.start_time();
  s.end = log.end_time();
  return s;
}

LogSummary SummarizeLog(const std::filesystem::path& path) { return SummarizeLog(LogReader(path)); }

std::string FormatLogSummary(const LogSummary& s) {
  std::string out = fmt::format("{}: {}, schema_version {}\n", s.path.string(), HumanBytes(s.file_size_bytes),
                                s.schema_version);
  out += fmt::format("duration {:.3f} s (t {} s .. {} s), {} messages in {} streams\n", s.duration().seconds(),
                     Seconds(s.start), Seconds(s.end), s.message_count(), s.streams.size());
  out += "metadata:\n";
  size_t key_width = 0;
  for (const auto& [k, v] : s.metadata) key_width = std::max(key_width, k.size());
  for (const auto& [k, v] : s.metadata) out += fmt::format("  {:<{}}  {}\n", k, key_width, MetadataText(k, v));

  out += "streams:\n";
  const std::vector<std::string> header = {"name", "type", "frame", "count", "rate_hz", "first_s", "last_s", "duration_s"};
  std::vector<std::vector<std::string>> rows = {header};
  for (const StreamInfo& st : s.streams) {
    const bool any = st.count > 0;
    rows.push_back({st.name, st.type_name, FrameText(st), std::to_string(st.count), fmt::format("{:.2f}", st.rate_hz()),
                    any ? Seconds(st.first) : "-", any ? Seconds(st.last) : "-",
                    fmt::format("{:.3f}", st.duration().seconds())});
  }
  std::vector<size_t> width(header.size(), 0);
  for (const auto& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  for (const auto& row : rows) {
    std::string line;
    for (size_t i = 0; i < row.size(); ++i) {
      const bool numeric = i >= 3;  // right-align the numbers
      line += numeric ? fmt::format("  {:>{}}", row[i], width[i]) : fmt::format("  {:<{}}", row[i], width[i]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

Json LogSummaryJson(const LogSummary& s) {
  Json j;
  j["file"] = s.path.string();
  j["file_size_bytes"] = s.file_size_bytes;
  j["schema_version"] = s.schema_version;
  j["start_s"] = s.start.seconds();
  j["end_s"] = s.end.seconds();
  j["duration_s"] = s.duration().seconds();
  j["start_ns"] = s.start.nanoseconds();
  j["end_ns"] = s.end.nanoseconds();
  j["message_count"] = s.message_count();
  Json meta = Json::object();
  for (const auto& [k, v] : s.metadata) {
    if (k == "sensor_configs") {
      Json parsed = Json::parse(v, nullptr, false);
      meta[k] = parsed.is_discarded() ? Json(v) : parsed;
    } else {
      meta[k] = v;
    }
  }
  j["metadata"] = meta;
  Json streams = Json::array();
  for (const StreamInfo& st : s.streams) {
    Json o;
    o["name"] = st.name;
    o["type"] = st.type_name;
    o["frame_id"] = st.frame_id;
    o["child_frame_id"] = st.child_frame_id;
    o["count"] = st.count;
    o["rate_hz"] = st.rate_hz();
    if (st.count > 0) {
      o["first_s"] = st.first.seconds();
      o["last_s"] = st.last.seconds();
      o["first_ns"] = st.first.nanoseconds();
      o["last_ns"] = st.last.nanoseconds();
    } else {
      o["first_s"] = nullptr;
      o["last_s"] = nullptr;
      o["first_ns"] = nullptr;
      o["last_ns"] = nullptr;
    }
    o["duration_s"] = st.duration().seconds();
    streams.push_back(std::move(o));
  }
  j["streams"] = std::move(streams);
  return j;
}

}  // namespace sws::io
