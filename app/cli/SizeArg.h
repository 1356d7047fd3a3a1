#pragma once

#include <string>
#include <utility>

namespace evograsp::cli {

// "--size 800x600": an image size in pixels, each side 16 to 8192. `option` names the option in
// the UsageError thrown for anything else.
std::pair<int, int> parseSize(const std::string& text, const std::string& option);

}  // namespace evograsp::cli
