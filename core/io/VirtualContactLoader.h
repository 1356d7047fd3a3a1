#pragma once

#include <filesystem>
#include <vector>

#include "core/model/HandModel.h"

namespace evograsp::io {

// Reads a GraspIt! virtual-contact file and attaches each contact to its link of `hand`
// (finger_number −1 = palm). Throws LoadError for unknown links or malformed values.
std::vector<VirtualContact> loadVirtualContacts(const std::filesystem::path& file,
                                                const HandModel& hand);

}  // namespace evograsp::io
