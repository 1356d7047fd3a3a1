#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace evograsp::io {

// Finds the built-in hands and objects by short name ("barrett", "glass"). Searched in order:
// $EVOGRASP_RESOURCES, <exe dir>/../share/evograsp/resources (installed), and the source tree
// the binary was built from. A value type: callers pass it where names are resolved.
class ResourceLocator {
 public:
  // Uses the environment and the running executable's location.
  static ResourceLocator fromEnvironment();
  explicit ResourceLocator(std::vector<std::filesystem::path> roots);

  const std::vector<std::filesystem::path>& roots() const { return roots_; }

  // A path to an existing file is returned as it is; otherwise the name is looked up as
  // hands/<name>/<name>.xml (or objects/<name>.xml). Throws LoadError listing what is available.
  std::filesystem::path hand(const std::string& name_or_path) const;
  std::filesystem::path object(const std::string& name_or_path) const;

  std::vector<std::string> handNames() const;
  std::vector<std::string> objectNames() const;

 private:
  std::filesystem::path locate(const std::string& name_or_path, const char* kind,
                               std::filesystem::path (*in_root)(const std::filesystem::path&,
                                                                const std::string&),
                               std::vector<std::string> (ResourceLocator::*available)()
                                   const) const;

  std::vector<std::filesystem::path> roots_;
};

}  // namespace evograsp::io
