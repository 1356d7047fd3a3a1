#pragma once

#include <string>

#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"

namespace evograsp::store {

// Content hashes (hex) of what a model's files hold, not of their names or folders: the same
// mesh under another name, or the same hand copied elsewhere, is the same model.
// An object: its mesh (after scaling) and material. A hand: each link's mesh, material and
// placement in the kinematic tree, the joints, DOFs, eigengrasps and virtual contacts.
std::string objectContentHash(const ObjectModel& object);
std::string handContentHash(const HandModel& hand);

}  // namespace evograsp::store
