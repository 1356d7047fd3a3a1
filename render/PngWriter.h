#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace evograsp::render {

// An 8-bit RGBA PNG of `rgba` (width × height × 4 bytes, rows top-down). Coin writes PNG only
// through simage, which Debian's Coin lacks, so the few lines of format live here.
// Returns an empty vector when the sizes do not agree.
std::vector<std::uint8_t> encodePng(int width, int height, const std::vector<std::uint8_t>& rgba);

// Writes encodePng's bytes to `path`. False with a message in `error` when the image is
// inconsistent or the file cannot be written; never throws for I/O.
bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
              std::string& error);

}  // namespace evograsp::render
