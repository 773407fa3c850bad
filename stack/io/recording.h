// A recorded run as the offline pipelines read it: named streams of messages, each in time order,
// and metadata (the robot's sensor configs, the world). A .swslog (LogReader, swslog_reader.h) is
// one source; a run held in memory (MemoryRecording) is another, so the mapping pipeline can be
// fed by anything that can list its messages (a live trike, a test, an importer).
//
//   LogCursor replay = recording.Merge({"lidar_left", "wheel_ticks"});
//   while (std::optional<LogRecord> r = replay.Next()) Dispatch(r->stream->name, r->message);
#pragma once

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

// A stream: its name, message type and frames, how many messages and their time span.
struct StreamInfo {
  std::string name;                 // stream (for a log: table) name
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
// recording that made it. Move-only.
class LogCursor {
 public:
  // What a recording implements: the next message, or nullopt at the end.
  class Source {
   public:
    virtual ~Source() = default;
    virtual std::optional<LogRecord> Next() = 0;
  };

  LogCursor() = default;  // at its end
  explicit LogCursor(std::unique_ptr<Source> source) : source_(std::move(source)) {}
  // The next message, or nullopt at the end. Throws InputError for a corrupt message.
  std::optional<LogRecord> Next() { return source_ ? source_->Next() : std::nullopt; }

 private:
  std::unique_ptr<Source> source_;
};

class Recording {
 public:
  virtual ~Recording() = default;

  // What messages call it: a log's path.
  virtual std::string name() const = 0;
  // Every metadata key and its text value (sensor_configs is JSON text).
  virtual const std::map<std::string, std::string>& metadata() const = 0;
  // All streams, sorted by name.
  virtual const std::vector<StreamInfo>& streams() const = 0;
  // Several streams merged in time order (ties: in the order given). Throws InputError naming
  // the recording when a stream is absent, named twice, or of a type this build cannot read.
  virtual LogCursor Merge(const std::vector<std::string>& streams, const TimeRange& range = {}) const = 0;

  // The value of a metadata key, or nullopt.
  std::optional<std::string> Metadata(std::string_view key) const;
  const StreamInfo* FindStream(std::string_view name) const;
  // Throws InputError naming the recording and the stream and listing the streams present.
  const StreamInfo& Stream(std::string_view name) const;
  // Earliest first and latest last stamp over all non-empty streams (zero when there are none).
  Time start_time() const;
  Time end_time() const;
  Duration duration() const { return end_time() - start_time(); }
  // One stream as a cursor.
  LogCursor Iterate(std::string_view stream, const TimeRange& range = {}) const { return Merge({std::string(stream)}, range); }
  // Every stream of a readable type, merged (ties: by stream name).
  LogCursor MergeAll(const TimeRange& range = {}) const;
  // All messages of one stream, in time order. Throws InputError when the stream is absent or
  // holds another type.
  template <class T>
  std::vector<T> Read(std::string_view stream, const TimeRange& range = {}) const;

 protected:
  // "<name>: <what>" as an InputError.
  [[noreturn]] void Fail(const std::string& what) const;
  // Checks the streams Merge is given: present, named once, readable.
  std::vector<const StreamInfo*> MergedStreams(const std::vector<std::string>& streams) const;
};

// A recording held in memory: declare its streams, then add their messages, each stream's in time
// order (declaring a stream invalidates the cursors and records read before).
class MemoryRecording : public Recording {
 public:
  explicit MemoryRecording(std::string name, std::map<std::string, std::string> metadata = {});

  // Declares a stream; throws InputError when it exists or frame_id is empty.
  void AddStream(std::string_view name, MessageType type, std::string_view frame_id, std::string_view child_frame_id = "");
  // Appends a message; throws InputError when the stream is unknown, of another type, or the
  // message is older than the stream's last.
  void Add(std::string_view stream, LogMessage message);
  void SetMetadata(const std::string& key, const std::string& value) { metadata_[key] = value; }

  std::string name() const override { return name_; }
  const std::map<std::string, std::string>& metadata() const override { return metadata_; }
  const std::vector<StreamInfo>& streams() const override { return streams_; }
  LogCursor Merge(const std::vector<std::string>& streams, const TimeRange& range = {}) const override;

 private:
  std::string name_;
  std::map<std::string, std::string> metadata_;
  std::vector<StreamInfo> streams_;                    // sorted by name
  std::map<std::string, std::vector<LogMessage>> messages_;  // by stream
};

// Every message of `from`'s readable streams, and its metadata, in memory.
MemoryRecording CopyToMemory(const Recording& from);

}  // namespace sws::io
