#include "core/io/MujocoCompile.h"

#include <mutex>

#include "core/Errors.h"

namespace evograsp::io {

namespace {

// MuJoCo reports warnings through one process-wide handler, printing them to stdout by default
// (where the CLI's JSON goes). The handler installed here hands each warning to the scope open
// on the thread that raised it. MuJoCo's compiler swaps handlers while it runs, so compiles are
// serialised.
std::mutex mujoco_compile_mutex;
thread_local std::vector<std::string>* scope_warnings = nullptr;

void collectWarning(const char* message) {
  if (scope_warnings) scope_warnings->emplace_back(message);
}

}  // namespace

MujocoWarningScope::MujocoWarningScope(std::vector<std::string>& warnings)
    : previous_(scope_warnings) {
  static std::once_flag installed;
  std::call_once(installed, [] { mju_user_warning = collectWarning; });
  scope_warnings = &warnings;
}

MujocoWarningScope::~MujocoWarningScope() {
  scope_warnings = previous_;
}

MujocoModel compileMjcf(const std::filesystem::path& file, const mjVFS* vfs,
                        std::vector<std::string>& warnings, const std::string& label) {
  if (!vfs && !std::filesystem::is_regular_file(file))
    throw LoadError(label, "", "cannot open the file");
  const std::lock_guard<std::mutex> lock(mujoco_compile_mutex);
  std::vector<std::string> collected;
  mjModel* model = nullptr;
  char error[2048] = "";
  {
    const MujocoWarningScope scope(collected);
    model = mj_loadXML(file.string().c_str(), vfs, error, sizeof error);
  }
  if (!model) throw LoadError(label, "", std::string("MuJoCo cannot compile it: ") + error);
  if (error[0] != '\0') collected.emplace_back(error);
  for (const std::string& w : collected) warnings.push_back(label + ": MuJoCo: " + w);
  return MujocoModel(model, mj_deleteModel);
}

}  // namespace evograsp::io
