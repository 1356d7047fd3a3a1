#include "core/io/FileCheck.h"

#include "core/Errors.h"

namespace evograsp::io {

bool fileExists(const std::filesystem::path& file) {
  std::error_code ec;
  return std::filesystem::exists(file, ec) && !ec;
}

bool regularFileExists(const std::filesystem::path& file) {
  std::error_code ec;
  return std::filesystem::is_regular_file(file, ec) && !ec;
}

void requireFile(const std::filesystem::path& file, const std::string& not_found,
                 const std::string& kind) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) {
    const std::string why =
        ec && ec != std::errc::no_such_file_or_directory ? " (" + ec.message() + ")" : "";
    throw LoadError(file.string(), "", not_found + why);
  }
  if (std::filesystem::is_directory(status))
    throw LoadError(file.string(), "", "is a directory, not a " + kind);
}

}  // namespace evograsp::io
