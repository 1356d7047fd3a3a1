#include "app/cli/SizeArg.h"

#include "app/cli/CommandLine.h"

namespace evograsp::cli {

std::pair<int, int> parseSize(const std::string& text, const std::string& option) {
  const auto x = text.find_first_of("xX");
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() <= 5 && s.find_first_not_of("0123456789") == std::string::npos;
  };
  const std::string w = x == std::string::npos ? "" : text.substr(0, x);
  const std::string h = x == std::string::npos ? "" : text.substr(x + 1);
  if (!digits(w) || !digits(h))
    throw UsageError{"--" + option + " expects WIDTHxHEIGHT in pixels (e.g. 800x600), got '" +
                     text + "'"};
  const int width = std::stoi(w), height = std::stoi(h);
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw UsageError{"--" + option + " " + text + ": each side must be between 16 and 8192 pixels"};
  return {width, height};
}

}  // namespace evograsp::cli
