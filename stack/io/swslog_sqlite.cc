#include "stack/io/swslog_sqlite.h"

#include <fmt/format.h>

#include <limits>
#include <utility>

#include "stack/common/error.h"

namespace sws::io::sqlite {

Database::Database(const std::filesystem::path& path, int flags, std::string display)
    : display_(std::move(display)) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(fmt::format("{}: cannot open ({})", display_, msg));
  }
  sqlite3_extended_result_codes(db_, 1);
}

Database::~Database() {
  if (db_) sqlite3_close_v2(db_);
}

Database::Database(Database&& o) noexcept
    : db_(std::exchange(o.db_, nullptr)), display_(std::move(o.display_)) {}

Database& Database::operator=(Database&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close_v2(db_);
    db_ = std::exchange(o.db_, nullptr);
    display_ = std::move(o.display_);
  }
  return *this;
}

void Database::Exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw InputError(fmt::format("{}: {} ({})", display_, msg, sql.substr(0, 80)));
  }
}

void Database::Close() {
  if (!db_) return;
  const int rc = sqlite3_close(db_);
  if (rc != SQLITE_OK) {
    throw InputError(fmt::format("{}: cannot close ({})", display_, sqlite3_errmsg(db_)));
  }
  db_ = nullptr;
}

void Database::Fail(std::string_view what) const {
  throw InputError(fmt::format("{}: {}: {}", display_, what, db_ ? sqlite3_errmsg(db_) : "not open"));
}

Statement::Statement(const Database& db, const std::string& sql) : db_(&db), sql_(sql) {
  if (sqlite3_prepare_v3(db.get(), sql.c_str(), static_cast<int>(sql.size() + 1), SQLITE_PREPARE_PERSISTENT,
                         &stmt_, nullptr) != SQLITE_OK) {
    db.Fail(fmt::format("cannot prepare `{}`", sql));
  }
}

Statement::~Statement() {
  if (stmt_) sqlite3_finalize(stmt_);
}

Statement::Statement(Statement&& o) noexcept
    : db_(o.db_), stmt_(std::exchange(o.stmt_, nullptr)), sql_(std::move(o.sql_)) {}

Statement& Statement::operator=(Statement&& o) noexcept {
  if (this != &o) {
    if (stmt_) sqlite3_finalize(stmt_);
    db_ = o.db_;
    stmt_ = std::exchange(o.stmt_, nullptr);
    sql_ = std::move(o.sql_);
  }
  return *this;
}

namespace {
void CheckBind(const Database* db, int rc, int i) {
  if (rc != SQLITE_OK) db->Fail(fmt::format("cannot bind parameter {}", i + 1));
}
}  // namespace

void Statement::BindInt(int i, int64_t v) { CheckBind(db_, sqlite3_bind_int64(stmt_, i + 1, v), i); }
void Statement::BindDouble(int i, double v) { CheckBind(db_, sqlite3_bind_double(stmt_, i + 1, v), i); }
void Statement::BindText(int i, std::string_view v) {
  CheckBind(db_, sqlite3_bind_text64(stmt_, i + 1, v.data(), v.size(), SQLITE_STATIC, SQLITE_UTF8), i);
}
void Statement::BindBlob(int i, const void* data, size_t bytes) {
  if (bytes == 0) {
    CheckBind(db_, sqlite3_bind_zeroblob(stmt_, i + 1, 0), i);
  } else {
    CheckBind(db_, sqlite3_bind_blob64(stmt_, i + 1, data, bytes, SQLITE_STATIC), i);
  }
}
void Statement::BindNull(int i) { CheckBind(db_, sqlite3_bind_null(stmt_, i + 1), i); }

bool Statement::Step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  db_->Fail(fmt::format("`{}` failed", sql_.substr(0, 60)));
}

void Statement::Run() {
  const int rc = sqlite3_step(stmt_);
  if (rc != SQLITE_DONE && rc != SQLITE_ROW) {
    sqlite3_reset(stmt_);
    db_->Fail(fmt::format("`{}` failed", sql_.substr(0, 60)));
  }
  sqlite3_reset(stmt_);
}

void Statement::Reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

bool Statement::IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
int64_t Statement::Int(int col) const { return sqlite3_column_int64(stmt_, col); }
double Statement::Double(int col) const {
  if (IsNull(col)) return std::numeric_limits<double>::quiet_NaN();
  return sqlite3_column_double(stmt_, col);
}
std::string Statement::Text(int col) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, col));
  return p ? std::string(p, static_cast<size_t>(sqlite3_column_bytes(stmt_, col))) : std::string();
}
std::string_view Statement::Blob(int col) const {
  const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, col));
  const int n = sqlite3_column_bytes(stmt_, col);
  return p ? std::string_view(p, static_cast<size_t>(n)) : std::string_view();
}

std::string Quote(std::string_view identifier) {
  std::string out = "\"";
  for (char c : identifier) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

}  // namespace sws::io::sqlite
