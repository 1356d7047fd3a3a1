#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/HandModel.h"

namespace evograsp::io {

// `contacts` of `hand` in GraspIt!'s virtual-contact file format (graspit-notes 4.2), with every
// number printed to round-trip exactly: loadVirtualContacts gives the same contacts back.
std::string virtualContactsXml(const HandModel& hand, const std::vector<VirtualContact>& contacts);

// Writes virtualContactsXml to `file` (through a temporary name, so a failed write leaves no
// half file). Throws Error naming the file when it cannot be written.
void writeVirtualContacts(const std::filesystem::path& file, const HandModel& hand,
                          const std::vector<VirtualContact>& contacts);

}  // namespace evograsp::io
