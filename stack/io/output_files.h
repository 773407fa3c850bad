// Output that is either complete or absent. Results are written to temporary names and renamed
// into place only when everything succeeded, so an interrupted or failed run never leaves a file
// that looks complete.
#pragma once

#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace sws::io {

// Writes `contents` to `path` via a temporary file in the same folder and a rename. Throws
// InputError naming the path when the folder is missing or not writable.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view contents);

// Several files that appear together. Add() stages each file in a hidden folder inside `dir`
// (creating `dir` if needed); Commit() renames them all into `dir`. Destroying an uncommitted
// OutputDirectory removes the staging folder and everything in it. Add and StagePath may be
// called from several threads at once (a batch prepares its worlds in parallel).
class OutputDirectory {
 public:
  // Throws InputError when `dir` cannot be created or written.
  explicit OutputDirectory(std::filesystem::path dir);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  // `name` may include folders ("runs/a/metrics.json"); they are created.
  void Add(const std::string& name, std::string_view contents);
  // Path in the staging folder for a file another library writes itself (an image, a log);
  // it is moved into place with the rest on Commit().
  std::filesystem::path StagePath(const std::string& name);
  // Takes a staged file back out (a log whose recording failed): not committed, removed if written.
  void Discard(const std::string& name);
  // Moves every staged file into place. Throws InputError, before moving any, when a staged file
  // was never written.
  void Commit();
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  bool created_dir_ = false;  // dir_ did not exist: removed again if nothing is committed
  std::filesystem::path staging_;
  std::mutex names_mutex_;  // guards names_
  std::vector<std::string> names_;
  bool committed_ = false;
};

}  // namespace sws::io
