// Thin RAII wrappers over the SQLite C API for the run log (internal to stack_log). Every error
// becomes an InputError that names the log file, so callers never see a bare SQLite code.
#pragma once

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sws::io::sqlite {

class Database {
 public:
  Database() = default;
  // Opens `path` with sqlite3_open_v2 `flags`; `display` names the file in messages.
  Database(const std::filesystem::path& path, int flags, std::string display);
  ~Database();
  Database(Database&& o) noexcept;
  Database& operator=(Database&& o) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* get() const { return db_; }
  const std::string& display() const { return display_; }
  bool is_open() const { return db_ != nullptr; }

  // Runs one or more statements without results.
  void Exec(const std::string& sql);
  // Closes the connection; throws if SQLite reports an error (statements still open).
  void Close();

  // Throws InputError "<file>: <what>: <sqlite message>".
  [[noreturn]] void Fail(std::string_view what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string display_;
};

class Statement {
 public:
  Statement() = default;
  Statement(const Database& db, const std::string& sql);
  ~Statement();
  Statement(Statement&& o) noexcept;
  Statement& operator=(Statement&& o) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool valid() const { return stmt_ != nullptr; }

  // Binders take 0-based indices (SQLite's are 1-based).
  void BindInt(int i, int64_t v);
  void BindDouble(int i, double v);
  void BindText(int i, std::string_view v);
  // Binds a BLOB; an empty span binds a zero-length BLOB (not NULL).
  void BindBlob(int i, const void* data, size_t bytes);
  void BindNull(int i);

  // Steps once: true when a row is available, false when done. Throws on error.
  bool Step();
  // Runs a statement without results to completion, then resets it for reuse.
  void Run();
  void Reset();

  bool IsNull(int col) const;
  int64_t Int(int col) const;
  // NULL (how SQLite stores NaN) reads as quiet NaN.
  double Double(int col) const;
  std::string Text(int col) const;
  // Pointer and size of a BLOB column; a zero-length BLOB gives size 0.
  std::string_view Blob(int col) const;

 private:
  const Database* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

// Double-quotes an identifier for SQL (names are validated before they get here).
std::string Quote(std::string_view identifier);

}  // namespace sws::io::sqlite
