#pragma once

#include <filesystem>
#include <string>

namespace evograsp::io {

// Whether `file` exists, never throwing: a name the system cannot even look up (too long, a
// component that is not a folder) counts as missing. std::filesystem's throwing queries would
// escape the loaders as a filesystem_error instead of a LoadError.
bool fileExists(const std::filesystem::path& file);
bool regularFileExists(const std::filesystem::path& file);

// A file to read: LoadError(file, "", not_found) when it is missing or cannot be looked up,
// "is a directory, not a …" when it is one.
void requireFile(const std::filesystem::path& file, const std::string& not_found,
                 const std::string& kind = "file");

}  // namespace evograsp::io
