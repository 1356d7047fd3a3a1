#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/model/HandModel.h"
#include "core/model/Material.h"

namespace evograsp::io {

// What a URDF file does not say about a hand. Each field, when set, wins over the sidecar file
// NAME.evograsp.json beside NAME.urdf, which may give "hand_root", "approach_direction"
// [x, y, z], "approach_reference_mm" [x, y, z], "closing" {"joint": +1 or -1} and "material".
struct UrdfLoadOptions {
  // Folders that `package://NAME/...` resolves against: each holds package NAME as a
  // subfolder or is package NAME itself. ROS_PACKAGE_PATH's folders are searched after these.
  std::vector<std::filesystem::path> package_paths;
  std::string hand_root;  // the link that is the palm; empty: the URDF's root
  std::optional<Eigen::Vector3d> approach_direction;  // in the palm frame; default +z
};

// Reads a URDF hand through urdfdom: the palm is the root link (or `hand_root`) with every link
// fixed to it, and each movable joint leaving it starts a finger, a serial chain of revolute,
// continuous and prismatic joints (fixed links merge into the link before them; mimic joints
// become couplings of the joint they mimic). Collision geometry (meshes through the mesh loader,
// boxes, cylinders and spheres meshed here) is converted from metres to millimetres. DOFs close
// toward their upper limits unless the sidecar's "closing" says -1. Throws LoadError naming the
// file and the element of the first problem.
HandModel loadUrdfHand(const std::filesystem::path& file, const UrdfLoadOptions& options = {},
                       const FrictionTable& friction = {});

}  // namespace evograsp::io
