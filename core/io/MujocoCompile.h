#pragma once

// MuJoCo's compiler behind one call, for the MJCF loader and the physics check (the only code
// that includes MuJoCo).
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace evograsp::io {

using MujocoModel = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;

// While one lives, MuJoCo's warnings raised on this thread are appended to `warnings` rather
// than printed.
class MujocoWarningScope {
 public:
  explicit MujocoWarningScope(std::vector<std::string>& warnings);
  ~MujocoWarningScope();
  MujocoWarningScope(const MujocoWarningScope&) = delete;
  MujocoWarningScope& operator=(const MujocoWarningScope&) = delete;

 private:
  std::vector<std::string>* previous_;
};

// Compiles `file` (from `vfs` when given, else from disk). MuJoCo's warnings, which it would
// print, go to `warnings` instead. Throws LoadError naming `label` (the file a user knows) with
// MuJoCo's message.
MujocoModel compileMjcf(const std::filesystem::path& file, const mjVFS* vfs,
                        std::vector<std::string>& warnings, const std::string& label);

}  // namespace evograsp::io
