#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/HandSidecar.h"
#include "core/model/HandModel.h"
#include "core/model/Material.h"

namespace evograsp::io {

// Reads a URDF hand through urdfdom: the palm is the root link (or `hand_root`) with every link
// fixed to it, and each movable joint leaving it starts a finger, a serial chain of revolute,
// continuous and prismatic joints (fixed links merge into the link before them; mimic joints
// become couplings of the joint they mimic). Collision geometry (meshes through the mesh loader,
// boxes, cylinders and spheres meshed here) is converted from metres to millimetres. DOFs close
// toward their upper limits unless the sidecar (HandSidecar.h) says otherwise. Throws LoadError
// naming the file and the element of the first problem.
HandModel loadUrdfHand(const std::filesystem::path& file, const HandFileOptions& options = {},
                       const FrictionTable& friction = {});

}  // namespace evograsp::io
