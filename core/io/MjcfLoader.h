#pragma once

#include <filesystem>

#include "core/io/HandSidecar.h"
#include "core/model/HandModel.h"
#include "core/model/Material.h"

namespace evograsp::io {

// True when `file` is an MJCF model (its root element is <mujoco>).
bool isMjcfFile(const std::filesystem::path& file);

// Reads an MJCF hand through MuJoCo's own compiler (mj_loadXML). The palm is the first body of
// the world (or `hand_root`) with the bodies welded to it; each body with hinge or slide joints
// is a finger link after them, and a finger is a serial chain of such bodies. A body's several
// joints compose as in MuJoCo. Joint equalities of the form q1 = a0 + a1·q2, and tendon
// equalities fixing a two-joint fixed tendon's length, become couplings; DOF values are MuJoCo's
// qpos (millimetres for slides). Collision geoms (contype or conaffinity set; the visual ones,
// with a warning, when a body has none) give each link's mesh, primitives meshed here, in
// millimetres. <contact><exclude> pairs become disabled collisions. What MJCF does not say comes
// from the sidecar (HandSidecar.h). Throws LoadError naming the file and the element.
HandModel loadMjcfHand(const std::filesystem::path& file, const HandFileOptions& options = {},
                       const FrictionTable& friction = {});

}  // namespace evograsp::io
