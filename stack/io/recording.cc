#include "stack/io/recording.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "stack/common/error.h"

namespace sws::io {

double StreamInfo::rate_hz() const {
  const double d = duration().seconds();
  return count >= 2 && d > 0 ? static_cast<double>(count - 1) / d : 0.0;
}

// ---- Recording

void Recording::Fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", name(), what)); }

std::optional<std::string> Recording::Metadata(std::string_view key) const {
  const auto& all = metadata();
  auto it = all.find(std::string(key));
  if (it == all.end()) return std::nullopt;
  return it->second;
}

const StreamInfo* Recording::FindStream(std::string_view name) const {
  for (const StreamInfo& s : streams()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

const StreamInfo& Recording::Stream(std::string_view stream) const {
  const StreamInfo* s = FindStream(stream);
  if (!s) {
    std::string present;
    for (const StreamInfo& i : streams()) present += (present.empty() ? "streams present: " : ", ") + i.name;
    Fail(fmt::format("no stream '{}' ({})", stream, present.empty() ? "the log has no streams" : present));
  }
  return *s;
}

Time Recording::start_time() const {
  std::optional<Time> t;
  for (const StreamInfo& s : streams()) {
    if (s.count > 0 && (!t || s.first < *t)) t = s.first;
  }
  return t.value_or(Time());
}

Time Recording::end_time() const {
  std::optional<Time> t;
  for (const StreamInfo& s : streams()) {
    if (s.count > 0 && (!t || s.last > *t)) t = s.last;
  }
  return t.value_or(Time());
}

LogCursor Recording::MergeAll(const TimeRange& range) const {
  std::vector<std::string> names;
  for (const StreamInfo& s : streams()) {
    if (s.type) names.push_back(s.name);
  }
  return Merge(names, range);
}

std::vector<const StreamInfo*> Recording::MergedStreams(const std::vector<std::string>& names) const {
  std::vector<const StreamInfo*> out;
  std::set<std::string_view> seen;
  for (const std::string& name : names) {
    const StreamInfo& info = Stream(name);
    if (!seen.insert(info.name).second) Fail(fmt::format("stream '{}' named twice", name));
    if (!info.type) Fail(fmt::format("stream '{}' holds {} messages, a type this build of sws cannot read", name, info.type_name));
    out.push_back(&info);
  }
  return out;
}

template <class T>
std::vector<T> Recording::Read(std::string_view stream, const TimeRange& range) const {
  const StreamInfo& info = Stream(stream);
  constexpr MessageType want = MessageTypeOf<T>;
  if (info.type != want) Fail(fmt::format("stream '{}' holds {} messages, not {}", info.name, info.type_name, MessageTypeName(want)));
  std::vector<T> out;
  out.reserve(static_cast<size_t>(info.count));
  LogCursor c = Iterate(stream, range);
  while (std::optional<LogRecord> r = c.Next()) out.push_back(std::get<T>(std::move(r->message)));
  return out;
}

template std::vector<msgs::LaserScan> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::PointCloud> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::DepthImage> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::WheelTicks> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::Imu> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::GpsFix> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::ServoAngle> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::VelocityCommand> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::PoseStamped> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::SpeedSteering> Recording::Read(std::string_view, const TimeRange&) const;
template std::vector<msgs::PoleDetections> Recording::Read(std::string_view, const TimeRange&) const;

// ---- MemoryRecording

namespace {

// Merges in-memory streams: the oldest next message, ties in the order the streams were named.
class MemoryCursor : public LogCursor::Source {
 public:
  struct Stream {
    const StreamInfo* info;
    const std::vector<LogMessage>* messages;
    size_t next, end;
  };
  explicit MemoryCursor(std::vector<Stream> streams) : streams_(std::move(streams)) {}
  std::optional<LogRecord> Next() override {
    Stream* best = nullptr;
    for (Stream& s : streams_) {
      if (s.next < s.end && (!best || StampOf((*s.messages)[s.next]) < StampOf((*best->messages)[best->next]))) best = &s;
    }
    if (!best) return std::nullopt;
    const size_t k = best->next++;
    return LogRecord{best->info, static_cast<int64_t>(k), (*best->messages)[k]};
  }

 private:
  std::vector<Stream> streams_;
};

}  // namespace

MemoryRecording::MemoryRecording(std::string name, std::map<std::string, std::string> metadata)
    : name_(std::move(name)), metadata_(std::move(metadata)) {}

void MemoryRecording::AddStream(std::string_view stream, MessageType type, std::string_view frame_id,
                                std::string_view child_frame_id) {
  if (FindStream(stream)) Fail(fmt::format("stream '{}' declared twice", stream));
  if (frame_id.empty()) Fail(fmt::format("stream '{}' needs a frame_id", stream));
  StreamInfo info;
  info.name = std::string(stream);
  info.type_name = std::string(MessageTypeName(type));
  info.type = type;
  info.frame_id = std::string(frame_id);
  info.child_frame_id = std::string(child_frame_id);
  const auto at = std::lower_bound(streams_.begin(), streams_.end(), info.name,
                                   [](const StreamInfo& s, const std::string& n) { return s.name < n; });
  streams_.insert(at, std::move(info));
  messages_[std::string(stream)];
}

void MemoryRecording::Add(std::string_view stream, LogMessage message) {
  const auto it = std::find_if(streams_.begin(), streams_.end(), [&](const StreamInfo& s) { return s.name == stream; });
  if (it == streams_.end()) Fail(fmt::format("no stream '{}' to add a message to", stream));
  StreamInfo& info = *it;
  if (TypeOf(message) != info.type) {
    Fail(fmt::format("stream '{}' holds {} messages, not {}", info.name, info.type_name, MessageTypeName(TypeOf(message))));
  }
  const Time t = StampOf(message);
  if (info.count > 0 && t < info.last) {
    Fail(fmt::format("stream '{}': a message at t_ns {} is older than the one before ({})", info.name, t.nanoseconds(),
                     info.last.nanoseconds()));
  }
  if (info.count == 0) info.first = t;
  info.last = t;
  ++info.count;
  messages_[info.name].push_back(std::move(message));
}

LogCursor MemoryRecording::Merge(const std::vector<std::string>& names, const TimeRange& range) const {
  std::vector<MemoryCursor::Stream> streams;
  for (const StreamInfo* info : MergedStreams(names)) {
    const std::vector<LogMessage>& m = messages_.at(info->name);
    const auto stamp_before = [](const LogMessage& a, Time t) { return StampOf(a) < t; };
    const size_t begin = std::lower_bound(m.begin(), m.end(), range.begin, stamp_before) - m.begin();
    const size_t end = std::lower_bound(m.begin(), m.end(), range.end, stamp_before) - m.begin();
    streams.push_back({info, &m, begin, end});
  }
  return LogCursor(std::make_unique<MemoryCursor>(std::move(streams)));
}

MemoryRecording CopyToMemory(const Recording& from) {
  MemoryRecording copy(from.name(), from.metadata());
  for (const StreamInfo& s : from.streams()) {
    if (!s.type) continue;
    copy.AddStream(s.name, *s.type, s.frame_id, s.child_frame_id);
  }
  LogCursor all = from.MergeAll();
  while (std::optional<LogRecord> r = all.Next()) copy.Add(r->stream->name, std::move(r->message));
  return copy;
}

}  // namespace sws::io
