#include "stack/io/output_files.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "stack/common/error.h"

namespace sws::io {
namespace fs = std::filesystem;

namespace {

void WriteFile(const fs::path& path, std::string_view contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(fmt::format("{}: cannot write ({})", path.string(), std::strerror(errno)));
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw InputError(fmt::format("{}: write failed ({})", path.string(), std::strerror(errno)));
}

}  // namespace

void WriteFileAtomically(const fs::path& path, std::string_view contents) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(folder)) {
    throw InputError(fmt::format("{}: cannot write: folder {} does not exist", path.string(), folder.string()));
  }
  const fs::path tmp = folder / fmt::format(".{}.tmp-{}", path.filename().string(), getpid());
  try {
    WriteFile(tmp, contents);
    fs::rename(tmp, path);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

OutputDirectory::OutputDirectory(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  created_dir_ = !fs::exists(dir_, ec);
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw InputError(fmt::format("{}: cannot create output folder ({})", dir_.string(),
                                 ec ? ec.message() : "a file of that name exists"));
  }
  staging_ = dir_ / fmt::format(".staging-{}", getpid());
  fs::create_directory(staging_, ec);
  if (ec) throw InputError(fmt::format("{}: output folder is not writable ({})", dir_.string(), ec.message()));
}

OutputDirectory::~OutputDirectory() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!committed_ && created_dir_) fs::remove(dir_, ec);  // only if still empty
}

void OutputDirectory::Add(const std::string& name, std::string_view contents) {
  WriteFile(StagePath(name), contents);
}

fs::path OutputDirectory::StagePath(const std::string& name) {
  SWS_CHECK(!committed_, "OutputDirectory already committed");
  {
    const std::lock_guard lock(names_mutex_);
    names_.push_back(name);
  }
  const fs::path path = staging_ / name;
  fs::create_directories(path.parent_path());  // a name may have folders: "runs/a/metrics.json"
  return path;
}

void OutputDirectory::Discard(const std::string& name) {
  SWS_CHECK(!committed_, "OutputDirectory already committed");
  {
    const std::lock_guard lock(names_mutex_);
    std::erase(names_, name);
  }
  std::error_code ec;
  fs::remove(staging_ / name, ec);
}

void OutputDirectory::Commit() {
  SWS_CHECK(!committed_, "OutputDirectory committed twice");
  for (const std::string& name : names_) {
    if (!fs::exists(staging_ / name))
      throw InputError(fmt::format("{}: staged but never written; nothing was moved into place", (dir_ / name).string()));
  }
  for (const std::string& name : names_) {
    std::error_code ec;
    fs::create_directories((dir_ / name).parent_path(), ec);
    fs::rename(staging_ / name, dir_ / name, ec);
    if (ec) throw InputError(fmt::format("{}: cannot move into place ({})", (dir_ / name).string(), ec.message()));
  }
  committed_ = true;
}

}  // namespace sws::io
