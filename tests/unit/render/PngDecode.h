// A small, strict PNG reader for the render tests: 8-bit RGB or RGBA, no interlace. Written
// from the PNG specification independently of render/PngWriter so that the two check each other.
#pragma once

#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace evograsp::test {

struct DecodedPng {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // rows top-down
  std::string error;               // empty when the file decoded

  std::uint32_t pixel(int x, int y) const {
    const std::uint8_t* p = rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    return (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
  }
  std::size_t distinctColours() const {
    std::set<std::uint32_t> colours;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) colours.insert(pixel(x, y));
    return colours.size();
  }
  // Share of pixels that differ from the top-left one (the background).
  double foregroundFraction() const {
    if (width == 0 || height == 0) return 0.0;
    const std::uint32_t background = pixel(0, 0);
    std::size_t n = 0;
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) n += pixel(x, y) != background;
    return static_cast<double>(n) / (static_cast<double>(width) * height);
  }
};

inline std::uint32_t pngU32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

inline DecodedPng decodePng(const std::vector<std::uint8_t>& bytes) {
  DecodedPng png;
  static const std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) {
    png.error = "no PNG signature";
    return png;
  }
  int colour_type = -1;
  bool ended = false;
  std::vector<std::uint8_t> idat;
  for (std::size_t at = 8; at + 12 <= bytes.size() && !ended;) {
    const std::uint32_t length = pngU32(&bytes[at]);
    if (at + 12 + length > bytes.size()) {
      png.error = "truncated chunk";
      return png;
    }
    const std::string type(bytes.begin() + static_cast<long>(at) + 4,
                           bytes.begin() + static_cast<long>(at) + 8);
    const std::uint8_t* data = &bytes[at + 8];
    const uLong crc = crc32(crc32(0L, Z_NULL, 0), &bytes[at + 4], length + 4);
    if (crc != pngU32(data + length)) {
      png.error = "bad CRC in " + type;
      return png;
    }
    if (type == "IHDR") {
      png.width = static_cast<int>(pngU32(data));
      png.height = static_cast<int>(pngU32(data + 4));
      colour_type = data[9];
      if (data[8] != 8 || (colour_type != 2 && colour_type != 6) || data[12] != 0) {
        png.error = "unsupported IHDR";
        return png;
      }
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + length);
    } else if (type == "IEND") {
      ended = true;
    }
    at += 12 + length;
  }
  if (colour_type < 0 || !ended) {
    png.error = colour_type < 0 ? "no IHDR" : "no IEND";
    return png;
  }
  const std::size_t bpp = colour_type == 6 ? 4 : 3;
  const std::size_t stride = static_cast<std::size_t>(png.width) * bpp;
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(png.height) * (stride + 1));
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, idat.data(), idat.size()) != Z_OK ||
      raw_size != raw.size()) {
    png.error = "IDAT does not inflate to the image size";
    return png;
  }
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(png.height) * stride);
  for (std::size_t y = 0; y < static_cast<std::size_t>(png.height); ++y) {
    const std::uint8_t filter = raw[y * (stride + 1)];
    const std::uint8_t* in = &raw[y * (stride + 1) + 1];
    std::uint8_t* out = &rows[y * stride];
    const std::uint8_t* prev = y ? &rows[(y - 1) * stride] : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= bpp ? out[i - bpp] : 0, b = prev ? prev[i] : 0,
                c = (prev && i >= bpp) ? prev[i - bpp] : 0;
      int predicted = 0;
      switch (filter) {
        case 0:
          break;
        case 1:
          predicted = a;
          break;
        case 2:
          predicted = b;
          break;
        case 3:
          predicted = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predicted = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
          break;
        }
        default:
          png.error = "bad filter type";
          return png;
      }
      out[i] = static_cast<std::uint8_t>(in[i] + predicted);
    }
  }
  png.rgba.resize(static_cast<std::size_t>(png.width) * png.height * 4);
  for (std::size_t p = 0; p < static_cast<std::size_t>(png.width) * png.height; ++p)
    for (std::size_t k = 0; k < 4; ++k) png.rgba[4 * p + k] = k < bpp ? rows[p * bpp + k] : 255;
  return png;
}

inline DecodedPng readPngFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    DecodedPng png;
    png.error = "cannot open " + path;
    return png;
  }
  return decodePng(std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {}));
}

}  // namespace evograsp::test
