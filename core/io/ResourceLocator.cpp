#include "core/io/ResourceLocator.h"

#include <algorithm>
#include <cstdlib>
#include <set>
#include <system_error>

#include "core/Errors.h"
#include "core/io/FileCheck.h"

namespace evograsp::io {

namespace fs = std::filesystem;

namespace {
std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

bool looksLikePath(const std::string& s) {
  return s.find('/') != std::string::npos || s.find('.') != std::string::npos;
}
}  // namespace

ResourceLocator::ResourceLocator(std::vector<fs::path> roots) : roots_(std::move(roots)) {}

ResourceLocator ResourceLocator::fromEnvironment() {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("EVOGRASP_RESOURCES"); env && *env) roots.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path().parent_path() / "share" / "evograsp" / "resources");
#ifdef EVOGRASP_SOURCE_RESOURCE_DIR
  roots.emplace_back(EVOGRASP_SOURCE_RESOURCE_DIR);
#endif
  return ResourceLocator(std::move(roots));
}

// A path to an existing file as it is; else the first root's file that `in_root` names for it.
fs::path ResourceLocator::locate(const std::string& name_or_path, const char* kind,
                                 fs::path (*in_root)(const fs::path&, const std::string&),
                                 std::vector<std::string> (ResourceLocator::*available)()
                                     const) const {
  if (regularFileExists(name_or_path)) return name_or_path;
  if (!looksLikePath(name_or_path))
    for (const auto& root : roots_) {
      const fs::path p = in_root(root, name_or_path);
      if (regularFileExists(p)) return p;
    }
  throw LoadError(name_or_path, "",
                  looksLikePath(name_or_path)
                      ? "file not found"
                      : std::string("no such built-in ") + kind +
                            " (available: " + join((this->*available)()) + "), and no such file");
}

fs::path ResourceLocator::hand(const std::string& name_or_path) const {
  return locate(
      name_or_path, "hand",
      [](const fs::path& root, const std::string& name) {
        return root / "hands" / name / (name + ".xml");
      },
      &ResourceLocator::handNames);
}

fs::path ResourceLocator::object(const std::string& name_or_path) const {
  return locate(
      name_or_path, "object",
      [](const fs::path& root, const std::string& name) {
        return root / "objects" / (name + ".xml");
      },
      &ResourceLocator::objectNames);
}

std::vector<std::string> ResourceLocator::handNames() const {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& root : roots_)
    for (const auto& entry : fs::directory_iterator(root / "hands", ec))
      if (fs::is_regular_file(entry.path() / (entry.path().filename().string() + ".xml")))
        names.insert(entry.path().filename().string());
  return {names.begin(), names.end()};
}

std::vector<std::string> ResourceLocator::objectNames() const {
  std::set<std::string> names;
  std::error_code ec;
  for (const auto& root : roots_)
    for (const auto& entry : fs::directory_iterator(root / "objects", ec))
      if (entry.path().extension() == ".xml") names.insert(entry.path().stem().string());
  return {names.begin(), names.end()};
}

}  // namespace evograsp::io
