#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evograsp::io {

// `file` when it exists; otherwise the one file in the same folder whose name matches it but for
// letter case (GraspIt! hands written on case-insensitive disks name `part.IV` for `part.iv`),
// with a warning appended to `warnings`. Several such matches are an error naming them; none
// returns `file` unchanged, for the caller's own "not found" error.
std::filesystem::path existingOrCaseMatch(const std::filesystem::path& file,
                                          std::vector<std::string>& warnings);

}  // namespace evograsp::io
