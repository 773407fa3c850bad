#include "sim/model/model_loader.h"

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>

#include "stack/common/error.h"

namespace sws::sim {
namespace {

std::mutex g_warning_mutex;
std::vector<std::string>* g_warnings = nullptr;
void (*g_previous_handler)(const char*) = nullptr;

void CollectWarning(const char* message) {
  if (g_warnings) g_warnings->emplace_back(message);
}

[[noreturn]] void ExitOnMujocoError(const char* message) {
  std::fprintf(stderr, "error: MuJoCo: %s\n", message);
  std::exit(3);
}

}  // namespace

void InstallMujocoErrorHandler() { mju_user_error = ExitOnMujocoError; }

WarningCapture::WarningCapture() {
  g_warning_mutex.lock();
  g_warnings = new std::vector<std::string>();
  g_previous_handler = mju_user_warning;
  mju_user_warning = CollectWarning;
}

WarningCapture::~WarningCapture() {
  mju_user_warning = g_previous_handler;
  delete g_warnings;
  g_warnings = nullptr;
  g_warning_mutex.unlock();
}

std::vector<std::string> WarningCapture::Take() {
  std::vector<std::string> out;
  out.swap(*g_warnings);
  return out;
}

LoadedModel LoadModelFromString(const std::string& mjcf, const std::string& name) {
  InstallMujocoErrorHandler();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(mjcf.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(fmt::format("{}: cannot stage the model in MuJoCo's VFS (too large?)", name));
  }
  const int index = mj_findFileVFS(&vfs, name.c_str());
  std::memcpy(vfs.filedata[index], mjcf.data(), mjcf.size());
  LoadedModel out;
  {
    WarningCapture capture;
    char error[1000] = "";
    out.model.reset(mj_loadXML(name.c_str(), &vfs, error, sizeof(error)));
    out.warnings = capture.Take();
    if (!out.model) {
      mj_deleteVFS(&vfs);
      throw InputError(fmt::format("{}: MuJoCo cannot load the model: {}", name, error));
    }
    if (error[0]) out.warnings.emplace_back(error);
  }
  mj_deleteVFS(&vfs);
  return out;
}

LoadedModel LoadModelFromFile(const std::string& path) {
  InstallMujocoErrorHandler();
  if (!std::filesystem::exists(path)) throw InputError(fmt::format("{}: no such file", path));
  LoadedModel out;
  WarningCapture capture;
  char error[1000] = "";
  out.model.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  out.warnings = capture.Take();
  if (!out.model) throw InputError(fmt::format("{}: MuJoCo cannot load the model: {}", path, error));
  if (error[0]) out.warnings.emplace_back(error);
  return out;
}

}  // namespace sws::sim
