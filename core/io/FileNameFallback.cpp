#include "core/io/FileNameFallback.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "core/Errors.h"

namespace evograsp::io {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace

std::filesystem::path existingOrCaseMatch(const std::filesystem::path& file,
                                          std::vector<std::string>& warnings) {
  std::error_code ec;
  if (std::filesystem::exists(file, ec) || file.filename().empty()) return file;
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  const std::string wanted = lower(file.filename().string());
  std::vector<std::filesystem::path> matches;
  for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (lower(it->path().filename().string()) == wanted) matches.push_back(it->path());
  if (matches.empty()) return file;
  std::sort(matches.begin(), matches.end());
  if (matches.size() > 1) {
    std::string names;
    for (const auto& m : matches) names += (names.empty() ? "" : ", ") + m.filename().string();
    throw LoadError(file.string(), "",
                    "not found, and several files differ from it only in letter case (" + names +
                        "); rename the one meant");
  }
  warnings.push_back(file.string() + " not found; using " + matches.front().filename().string() +
                     ", whose name differs only in letter case");
  return matches.front();
}

}  // namespace evograsp::io
