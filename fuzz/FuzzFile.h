#pragma once

// The loaders read files by path, so each fuzz input is written to a file first: into a
// directory of its own per process, beside copies of whatever the file refers to.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace evograsp::fuzz {

inline const std::filesystem::path& workDirectory() {
  static const std::filesystem::path dir = [] {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "evograsp-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) std::abort();
    return std::filesystem::path(pattern);
  }();
  return dir;
}

inline std::filesystem::path writeInput(const std::filesystem::path& name, const std::uint8_t* data,
                                        std::size_t size) {
  const std::filesystem::path file = workDirectory() / name;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file;
}

// Copies a built-in resource (a folder or a file) into the work directory.
inline void copyResource(const std::filesystem::path& from, const std::filesystem::path& to) {
  const std::filesystem::path source = std::filesystem::path(EVOGRASP_FUZZ_RESOURCE_DIR) / from;
  std::filesystem::copy(
      source, workDirectory() / to,
      std::filesystem::copy_options::recursive | std::filesystem::copy_options::overwrite_existing);
}

}  // namespace evograsp::fuzz
