#include "stack/io/swslog_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>

#include "stack/common/error.h"
#include "stack/io/swslog_schema.h"
#include "stack/io/swslog_sqlite.h"

namespace sws::io {
namespace fs = std::filesystem;

// ---- The log's cursor: one SELECT per stream, merged by stamp.

namespace {

class SqliteCursor : public LogCursor::Source {
 public:
  struct Stream {
    const StreamInfo* info = nullptr;
    MessageType type{};
    sqlite::Statement select;
    bool has_row = false;
  };
  SqliteCursor(std::string display, std::vector<Stream> streams) : display_(std::move(display)), streams_(std::move(streams)) {}

  std::optional<LogRecord> Next() override {
    Stream* best = nullptr;
    int64_t best_t = 0;
    for (Stream& s : streams_) {
      if (!s.has_row) continue;
      const int64_t t = s.select.Int(1);
      if (!best || t < best_t) {
        best = &s;
        best_t = t;
      }
    }
    if (!best) return std::nullopt;
    const schema::RowContext where{display_, best->info->name, best->info->frame_id, best->info->child_frame_id};
    LogRecord r{best->info, best->select.Int(0), schema::Decode(best->select, best->type, where)};
    best->has_row = best->select.Step();
    return r;
  }

 private:
  std::string display_;
  std::vector<Stream> streams_;  // in tie-break order
};

}  // namespace

// ---- LogReader

struct LogReader::Impl {
  fs::path path;
  std::string display;
  sqlite::Database db;
  int schema_version = 0;
  std::map<std::string, std::string> metadata;
  std::vector<StreamInfo> streams;

  [[noreturn]] void Fail(const std::string& what) const { throw InputError(fmt::format("{}: {}", display, what)); }

  // First seq whose t_ns >= t (the stream's count when there is none); t_ns rises with seq.
  int64_t SeqAt(const StreamInfo& s, Time t) const {
    if (t.nanoseconds() == std::numeric_limits<int64_t>::min()) return 0;
    if (t.nanoseconds() == std::numeric_limits<int64_t>::max()) return std::numeric_limits<int64_t>::max();
    sqlite::Statement q(db, fmt::format("SELECT seq FROM {} WHERE t_ns >= ? ORDER BY t_ns, seq LIMIT 1",
                                        sqlite::Quote(s.name)));
    q.BindInt(0, t.nanoseconds());
    return q.Step() ? q.Int(0) : std::numeric_limits<int64_t>::max();
  }
};

namespace {

void CheckIsSqliteFile(const fs::path& path, const std::string& display) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) throw InputError(fmt::format("{}: no such file", display));
  if (fs::is_directory(st)) throw InputError(fmt::format("{}: is a folder, not a .swslog file", display));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot read ({})", display, std::strerror(errno)));
  char header[16] = {};
  in.read(header, sizeof header);
  if (in.gcount() != sizeof header || std::memcmp(header, "SQLite format 3\0", 16) != 0) {
    throw InputError(fmt::format("{}: not an SQLite file, so not a .swslog run log", display));
  }
}

}  // namespace

LogReader::LogReader(const fs::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.path = path;
  r.display = path.string();
  CheckIsSqliteFile(path, r.display);
  r.db = sqlite::Database(path, SQLITE_OPEN_READONLY | SQLITE_OPEN_NOMUTEX, r.display);

  // The writer's working name: still being written, or left by a run that was killed.
  const bool partial = path.extension() == ".partial";
  constexpr const char* kUnfinished =
      "an unfinished log (still being written, or its run was interrupted); a log gets its final name only "
      "when its writer finishes";
  std::set<std::string> tables;
  try {
    sqlite::Statement q(r.db, "SELECT name FROM sqlite_schema WHERE type = 'table'");
    while (q.Step()) tables.insert(q.Text(0));
  } catch (const InputError& e) {
    if (partial) r.Fail(kUnfinished);
    r.Fail(fmt::format("not a readable SQLite file ({})", e.what()));
  }
  if (!tables.contains("metadata")) {
    if (partial) r.Fail(kUnfinished);
    r.Fail("no metadata table: not a .swslog run log, or an unfinished one");
  }
  {
    sqlite::Statement q(r.db, "SELECT key, value FROM metadata");
    while (q.Step()) r.metadata[q.Text(0)] = q.Text(1);
  }
  auto version = r.metadata.find("schema_version");
  if (version == r.metadata.end()) r.Fail("metadata has no schema_version: not a .swslog run log");
  try {
    size_t used = 0;
    r.schema_version = std::stoi(version->second, &used);
    if (used != version->second.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    r.Fail(fmt::format("schema_version '{}' is not a number", version->second));
  }
  if (r.schema_version > kLogSchemaVersion) {
    r.Fail(fmt::format("schema_version {} is newer than this build of sws reads (up to {}); use a newer sws",
                       r.schema_version, kLogSchemaVersion));
  }
  if (r.schema_version < 1) r.Fail(fmt::format("schema_version {} is not valid (versions start at 1)", r.schema_version));

  if (!tables.contains("streams")) r.Fail("no streams table: not a .swslog run log");
  sqlite::Statement q(r.db,
                      "SELECT name, type, frame_id, child_frame_id, count, first_t_ns, last_t_ns FROM streams ORDER BY name");
  while (q.Step()) {
    StreamInfo s;
    s.name = q.Text(0);
    s.type_name = q.Text(1);
    s.type = ParseMessageType(s.type_name);
    s.frame_id = q.Text(2);
    s.child_frame_id = q.Text(3);
    s.count = q.Int(4);
    s.first = Time::FromNanoseconds(q.Int(5));
    s.last = Time::FromNanoseconds(q.Int(6));
    if (!tables.contains(s.name)) r.Fail(fmt::format("stream '{}' is listed but its table is missing", s.name));
    if (s.count < 0) r.Fail(fmt::format("stream '{}' has a negative count", s.name));
    r.streams.push_back(std::move(s));
  }
}

LogReader::~LogReader() = default;
LogReader::LogReader(LogReader&&) noexcept = default;
LogReader& LogReader::operator=(LogReader&&) noexcept = default;

const fs::path& LogReader::path() const { return impl_->path; }
int LogReader::schema_version() const { return impl_->schema_version; }
const std::map<std::string, std::string>& LogReader::metadata() const { return impl_->metadata; }

const std::vector<StreamInfo>& LogReader::streams() const { return impl_->streams; }

LogCursor LogReader::Merge(const std::vector<std::string>& names, const TimeRange& range) const {
  const Impl& r = *impl_;
  std::vector<SqliteCursor::Stream> streams;
  for (const StreamInfo* info : MergedStreams(names)) {
    SqliteCursor::Stream src;
    src.info = info;
    src.type = *info->type;
    try {
      src.select = sqlite::Statement(r.db, schema::SelectSql(info->name, src.type));
    } catch (const InputError& e) {
      r.Fail(fmt::format("stream '{}' does not have the columns of a {} table ({})", info->name, info->type_name, e.what()));
    }
    src.select.BindInt(0, r.SeqAt(*info, range.begin));
    src.select.BindInt(1, r.SeqAt(*info, range.end));
    src.has_row = src.select.Step();
    streams.push_back(std::move(src));
  }
  return LogCursor(std::make_unique<SqliteCursor>(r.display, std::move(streams)));
}

}  // namespace sws::io
