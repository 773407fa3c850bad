#include "stack/io/swslog_writer.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <set>
#include <system_error>
#include <vector>

#include "stack/common/error.h"
#include "stack/common/version.h"
#include "stack/io/swslog_schema.h"
#include "stack/io/swslog_sqlite.h"

namespace sws::io {
namespace fs = std::filesystem;

namespace {

// 'SWSL' in the SQLite header's application_id field, so `file` and tools can tell a run log.
constexpr int32_t kApplicationId = 0x5357534C;

const std::set<std::string, std::less<>> kReservedKeys = {
    "schema_version", "world", "robot", "seed", "clock", "software_version", "created_by", "sensor_configs"};

std::string FrameOf(const msgs::LaserScan& m) { return m.frame_id; }
std::string FrameOf(const msgs::PointCloud& m) { return m.frame_id; }
std::string FrameOf(const msgs::DepthImage& m) { return m.frame_id; }
std::string FrameOf(const msgs::Imu& m) { return m.frame_id; }
std::string FrameOf(const msgs::PoleDetections& m) { return m.frame_id; }
template <class T>
std::string FrameOf(const T&) {
  return {};
}

void FsyncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), directory ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

struct LogWriter::Impl {
  struct Stream {
    std::string name;
    MessageType type;
    std::string frame_id;
    std::string child_frame_id;
    sqlite::Statement insert;
    int64_t count = 0;
    Time first;
    Time last;
  };

  fs::path path;
  fs::path partial;
  std::string display;  // the final path, for messages
  LogMetadata metadata;
  LogWriterOptions options;
  sqlite::Database db;
  std::vector<std::unique_ptr<Stream>> streams;  // in declaration order
  std::map<std::string, Stream*, std::less<>> by_name;
  std::map<std::string, std::string> extra_metadata;
  bool finished = false;
  bool in_transaction = false;
  int64_t pending = 0;
  Time transaction_start;
  int64_t messages = 0;
  int64_t payload_bytes = 0;
  schema::BindScratch scratch;

  [[noreturn]] void Fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", display, what)); }

  Stream& Find(std::string_view name, MessageType type) {
    auto it = by_name.find(name);
    if (it == by_name.end()) Fail(fmt::format("write to undeclared stream '{}' (call AddStream first)", name));
    Stream& s = *it->second;
    if (s.type != type) {
      Fail(fmt::format("stream '{}' holds {} messages, not {}", name, MessageTypeName(s.type), MessageTypeName(type)));
    }
    return s;
  }

  void Begin(Time stamp) {
    db.Exec("BEGIN");
    in_transaction = true;
    pending = 0;
    transaction_start = stamp;
  }

  void Commit() {
    if (!in_transaction) return;
    db.Exec("COMMIT");
    in_transaction = false;
  }

  template <class T>
  void Write(std::string_view name, const T& m) {
    SWS_CHECK(!finished, "LogWriter::Write after Finish");
    Stream& s = Find(name, MessageTypeOf<T>);
    const std::string frame = FrameOf(m);
    if (!frame.empty() && frame != s.frame_id) {
      Fail(fmt::format("stream '{}' has frame_id '{}', but a message at t_ns {} has '{}'", s.name, s.frame_id,
                       m.stamp.nanoseconds(), frame));
    }
    if constexpr (std::is_same_v<T, msgs::PoseStamped>) {
      if (m.parent_frame != s.frame_id || m.child_frame != s.child_frame_id) {
        Fail(fmt::format("stream '{}' holds {}_from_{} poses, but a message at t_ns {} is {}_from_{}", s.name,
                         s.frame_id, s.child_frame_id, m.stamp.nanoseconds(), m.parent_frame, m.child_frame));
      }
    }
    if constexpr (std::is_same_v<T, msgs::LaserScan>) {
      if (!m.intensities.empty() && m.intensities.size() != m.ranges_m.size()) {
        Fail(fmt::format("stream '{}', t_ns {}: {} intensities for {} ranges", s.name, m.stamp.nanoseconds(),
                         m.intensities.size(), m.ranges_m.size()));
      }
    }
    if constexpr (std::is_same_v<T, msgs::PointCloud>) {
      if (!m.intensities.empty() && m.intensities.size() != m.points_m.size()) {
        Fail(fmt::format("stream '{}', t_ns {}: {} intensities for {} points", s.name, m.stamp.nanoseconds(),
                         m.intensities.size(), m.points_m.size()));
      }
    }
    if constexpr (std::is_same_v<T, msgs::DepthImage>) {
      if (m.width < 0 || m.height < 0 ||
          static_cast<size_t>(m.width) * static_cast<size_t>(m.height) != m.range_m.size()) {
        Fail(fmt::format("stream '{}', t_ns {}: a {} x {} image with {} ranges", s.name, m.stamp.nanoseconds(),
                         m.width, m.height, m.range_m.size()));
      }
    }
    if (s.count > 0 && m.stamp < s.last) {
      Fail(fmt::format("stream '{}': t_ns {} is earlier than the previous message's {} (write each stream in time order)",
                       s.name, m.stamp.nanoseconds(), s.last.nanoseconds()));
    }

    if (!in_transaction) Begin(m.stamp);
    s.insert.BindInt(0, s.count);
    s.insert.BindInt(1, m.stamp.nanoseconds());
    const size_t bytes = schema::Bind(s.insert, m, scratch);
    s.insert.Run();
    scratch.buffers.clear();
    scratch.double_buffers.clear();

    if (s.count == 0) s.first = m.stamp;
    s.last = m.stamp;
    ++s.count;
    ++messages;
    payload_bytes += static_cast<int64_t>(bytes);
    ++pending;
    if (pending >= options.messages_per_transaction || m.stamp - transaction_start >= options.time_per_transaction) {
      Commit();
    }
  }

  void WriteMetadata() {
    std::map<std::string, std::string> kv = metadata.extra;
    for (const auto& [k, v] : extra_metadata) kv[k] = v;
    kv["schema_version"] = std::to_string(kLogSchemaVersion);
    kv["world"] = metadata.world;
    kv["robot"] = metadata.robot;
    kv["seed"] = std::to_string(metadata.seed);
    kv["clock"] = metadata.clock;
    kv["software_version"] = metadata.software_version.empty() ? std::string(kVersion) : metadata.software_version;
    kv["created_by"] = metadata.created_by;
    kv["sensor_configs"] = metadata.sensor_configs.dump();
    db.Exec("CREATE TABLE metadata (key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    sqlite::Statement insert(db, "INSERT INTO metadata (key, value) VALUES (?, ?)");
    for (const auto& [k, v] : kv) {  // std::map: sorted, so the pages come out the same every time
      insert.BindText(0, k);
      insert.BindText(1, v);
      insert.Run();
    }
  }

  void WriteStreams() {
    sqlite::Statement update(
        db, "UPDATE streams SET count = ?, first_t_ns = ?, last_t_ns = ? WHERE name = ?");
    for (const auto& s : streams) {
      update.BindInt(0, s->count);
      if (s->count > 0) {
        update.BindInt(1, s->first.nanoseconds());
        update.BindInt(2, s->last.nanoseconds());
      } else {
        update.BindNull(1);
        update.BindNull(2);
      }
      update.BindText(3, s->name);
      update.Run();
      db.Exec(schema::CreateIndexSql(s->name));
    }
  }
};

LogWriter::LogWriter(fs::path path, LogMetadata metadata, LogWriterOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.path = std::move(path);
  w.partial = fs::path(w.path.string() + ".partial");
  w.display = w.path.string();
  w.metadata = std::move(metadata);
  w.options = options;
  for (const auto& [k, v] : w.metadata.extra) {
    if (kReservedKeys.contains(k)) w.Fail(fmt::format("metadata key '{}' is reserved; set the LogMetadata field", k));
  }
  if (w.metadata.clock != "sim" && w.metadata.clock != "unix") {
    w.Fail(fmt::format("clock '{}' is neither \"sim\" nor \"unix\"", w.metadata.clock));
  }
  if (options.page_size < 512 || options.page_size > 65536 || (options.page_size & (options.page_size - 1)) != 0) {
    w.Fail(fmt::format("page_size {} is not a power of two in [512, 65536]", options.page_size));
  }
  SWS_CHECK(options.messages_per_transaction > 0, "messages_per_transaction must be positive");

  const fs::path folder = w.path.has_parent_path() ? w.path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) w.Fail(fmt::format("cannot write: folder {} does not exist", folder.string()));
  if (fs::is_directory(w.path)) w.Fail("cannot write: a folder of that name exists");
  std::error_code ec;
  fs::remove(w.partial, ec);  // a stale partial from a killed run
  w.db = sqlite::Database(w.partial, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_NOMUTEX,
                          w.partial.string());
  try {
    // The rename in Finish() is the commit point, so the file needs no journal of its own; no
    // setting here depends on the host, so the same writes give the same bytes.
    w.db.Exec(fmt::format(
        "PRAGMA page_size = {}; PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF; "
        "PRAGMA locking_mode = EXCLUSIVE; PRAGMA temp_store = MEMORY; PRAGMA cache_size = -32768; "
        "PRAGMA encoding = 'UTF-8'; PRAGMA auto_vacuum = NONE; PRAGMA application_id = {}; "
        "PRAGMA user_version = {};",
        options.page_size, kApplicationId, kLogSchemaVersion));
    w.db.Exec(
        "CREATE TABLE streams (name TEXT PRIMARY KEY, type TEXT NOT NULL, frame_id TEXT NOT NULL, "
        "child_frame_id TEXT NOT NULL, count INTEGER NOT NULL, first_t_ns INTEGER, last_t_ns INTEGER)");
  } catch (...) {
    w.db = sqlite::Database();
    fs::remove(w.partial, ec);
    throw;
  }
}

LogWriter::~LogWriter() {
  if (!impl_ || impl_->finished) return;
  impl_->by_name.clear();
  for (auto& s : impl_->streams) s->insert = sqlite::Statement();
  impl_->db = sqlite::Database();  // sqlite3_close_v2
  std::error_code ec;
  fs::remove(impl_->partial, ec);
}

void LogWriter::AddStream(std::string_view name, MessageType type, std::string_view frame_id,
                          std::string_view child_frame_id) {
  Impl& w = *impl_;
  SWS_CHECK(!w.finished, "LogWriter::AddStream after Finish");
  if (!IsValidStreamName(name)) {
    w.Fail(fmt::format(
        "invalid stream name '{}': use [a-z][a-z0-9_]* (at most 63 characters, no \"__\", not an SQL keyword, "
        "not metadata, streams or sqlite_*)",
        name));
  }
  if (w.by_name.contains(name)) w.Fail(fmt::format("stream '{}' declared twice", name));
  if (frame_id.empty()) w.Fail(fmt::format("stream '{}' needs a frame_id", name));
  if (type == MessageType::kPoseStamped && child_frame_id.empty()) {
    w.Fail(fmt::format("PoseStamped stream '{}' needs a child_frame_id", name));
  }
  if (type != MessageType::kPoseStamped && !child_frame_id.empty()) {
    w.Fail(fmt::format("stream '{}': only PoseStamped streams have a child_frame_id", name));
  }
  w.Commit();  // DDL outside a data transaction keeps page order independent of batching
  w.db.Exec(schema::CreateTableSql(name, type));
  sqlite::Statement add(w.db,
                        "INSERT INTO streams (name, type, frame_id, child_frame_id, count) VALUES (?, ?, ?, ?, 0)");
  add.BindText(0, name);
  add.BindText(1, MessageTypeName(type));
  add.BindText(2, frame_id);
  add.BindText(3, child_frame_id);
  add.Run();

  auto s = std::make_unique<Impl::Stream>();
  s->name = std::string(name);
  s->type = type;
  s->frame_id = std::string(frame_id);
  s->child_frame_id = std::string(child_frame_id);
  s->insert = sqlite::Statement(w.db, schema::InsertSql(name, type));
  w.by_name.emplace(s->name, s.get());
  w.streams.push_back(std::move(s));
}

bool LogWriter::HasStream(std::string_view name) const { return impl_->by_name.contains(name); }

void LogWriter::Write(std::string_view stream, const msgs::LaserScan& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::PointCloud& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::DepthImage& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::WheelTicks& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::Imu& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::GpsFix& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::ServoAngle& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::VelocityCommand& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::PoseStamped& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::SpeedSteering& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const msgs::PoleDetections& m) { impl_->Write(stream, m); }
void LogWriter::Write(std::string_view stream, const LogMessage& m) {
  std::visit([&](const auto& msg) { impl_->Write(stream, msg); }, m);
}

void LogWriter::SetMetadata(const std::string& key, const std::string& value) {
  SWS_CHECK(!impl_->finished, "LogWriter::SetMetadata after Finish");
  if (kReservedKeys.contains(key)) impl_->Fail(fmt::format("metadata key '{}' is reserved; set the LogMetadata field", key));
  if (key.empty()) impl_->Fail("empty metadata key");
  impl_->extra_metadata[key] = value;
}

void LogWriter::Finish() {
  Impl& w = *impl_;
  SWS_CHECK(!w.finished, "LogWriter::Finish called twice");
  w.Commit();
  w.db.Exec("BEGIN");
  w.WriteStreams();
  w.WriteMetadata();  // last: a file without a metadata table is never a finished log
  w.db.Exec("COMMIT");
  w.by_name.clear();
  for (auto& s : w.streams) s->insert = sqlite::Statement();
  w.db.Close();
  if (w.options.sync_on_finish) FsyncPath(w.partial, false);
  std::error_code ec;
  fs::rename(w.partial, w.path, ec);
  if (ec) w.Fail(fmt::format("cannot move {} into place ({})", w.partial.string(), ec.message()));
  if (w.options.sync_on_finish) FsyncPath(w.path.has_parent_path() ? w.path.parent_path() : fs::path("."), true);
  w.finished = true;
}

void LogWriter::FinishAs(const fs::path& path) {
  SWS_CHECK(!impl_->finished, "LogWriter::FinishAs after Finish");
  impl_->path = path;
  Finish();
}

bool LogWriter::finished() const { return impl_->finished; }
const fs::path& LogWriter::path() const { return impl_->path; }
const fs::path& LogWriter::partial_path() const { return impl_->partial; }
int64_t LogWriter::message_count() const { return impl_->messages; }
int64_t LogWriter::payload_bytes() const { return impl_->payload_bytes; }

}  // namespace sws::io
