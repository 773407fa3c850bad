// Loading MJCF text into MuJoCo with errors and warnings captured, so a world that loads with a
// warning is seen as a defect rather than scrolling past on stderr.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace sws::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

struct LoadedModel {
  ModelPtr model;
  std::vector<std::string> warnings;  // MuJoCo warnings raised while compiling
};

// Compiles MJCF text through MuJoCo's virtual file system; `name` labels it in messages.
// Throws sws::InputError with MuJoCo's message when the model does not compile.
LoadedModel LoadModelFromString(const std::string& mjcf, const std::string& name = "model.xml");
// Compiles an MJCF file. Throws sws::InputError on a missing file or a compile error.
LoadedModel LoadModelFromFile(const std::string& path);

// Makes a MuJoCo error (mju_error) print its message and exit with code 3, instead of the default
// handler's "Press Enter to exit" that would hang a headless batch run. Idempotent; the loaders
// call it.
void InstallMujocoErrorHandler();

// Collects MuJoCo warnings (mju_user_warning) for its lifetime; not reentrant.
class WarningCapture {
 public:
  WarningCapture();
  ~WarningCapture();
  WarningCapture(const WarningCapture&) = delete;
  WarningCapture& operator=(const WarningCapture&) = delete;
  std::vector<std::string> Take();
};

}  // namespace sws::sim
