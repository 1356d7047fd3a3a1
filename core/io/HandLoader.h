#pragma once

#include <filesystem>

#include "core/io/UrdfLoader.h"
#include "core/model/HandModel.h"
#include "core/model/Material.h"

namespace evograsp::io {

// Reads a GraspIt! robot XML with everything it references: body files and their meshes
// (<robotdir>/iv/), the eigengrasp and virtual-contact files (<robotdir>/). Without an
// eigengrasp file the hand gets identity eigengrasps. A `.urdf` file goes to loadUrdfHand and an
// MJCF file (`.mjcf`, or `.xml` whose root is <mujoco>) to loadMjcfHand, with `options`.
// Throws LoadError naming the file and element of the first problem.
HandModel loadHand(const std::filesystem::path& file, const FrictionTable& friction = {},
                   const HandFileOptions& options = {});

}  // namespace evograsp::io
