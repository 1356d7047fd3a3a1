#pragma once

#include "core/model/HandModel.h"

namespace evograsp {

// The same hand with pure DH joints (every X_pre the identity), as GraspIt! files need: each
// chain's frames are rebuilt from its joint axes in the zero posture (the base on the first
// axis, each next frame's z on the next axis, x along the common normal), the constant DH
// parameters measured there, and each link's mesh, centre of mass and virtual contacts moved
// into its new frame. The link poses then differ from the original's by one fixed transform per
// link, at every posture.
HandModel withDhJoints(const HandModel& hand);

}  // namespace evograsp
