#include "render/PngWriter.h"

#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace evograsp::render {

namespace {

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  // PNG is big-endian throughout.
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

void putChunk(std::vector<std::uint8_t>& out, const char type[4],
              const std::vector<std::uint8_t>& data) {
  putU32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  // The CRC covers the type and the data, not the length.
  uLong crc = crc32(0L, Z_NULL, 0);
  crc = crc32(crc, out.data() + type_at, static_cast<uInt>(4 + data.size()));
  putU32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

std::vector<std::uint8_t> encodePng(int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0) return {};
  const auto w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  if (rgba.size() != w * h * 4) return {};

  // Each row gets filter type 1 (Sub): flat backgrounds become runs of zeros, which deflate
  // squeezes far better than raw colours.
  const std::size_t stride = w * 4;
  std::vector<std::uint8_t> raw(h * (stride + 1));
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba.data() + y * stride;
    std::uint8_t* dst = raw.data() + y * (stride + 1);
    dst[0] = 1;
    for (std::size_t i = 0; i < stride; ++i)
      dst[1 + i] = static_cast<std::uint8_t>(src[i] - (i >= 4 ? src[i - 4] : 0));
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<std::uint8_t> packed(packed_size);
  if (compress2(packed.data(), &packed_size, raw.data(), static_cast<uLong>(raw.size()), 6) != Z_OK)
    return {};
  packed.resize(packed_size);

  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  putU32(header, static_cast<std::uint32_t>(width));
  putU32(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, adaptive, no interlace
  putChunk(png, "IHDR", header);
  putChunk(png, "IDAT", packed);
  putChunk(png, "IEND", {});
  return png;
}

bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba,
              std::string& error) {
  const std::vector<std::uint8_t> png = encodePng(width, height, rgba);
  if (png.empty()) {
    error = "cannot encode a " + std::to_string(width) + "x" + std::to_string(height) +
            " PNG from " + std::to_string(rgba.size()) + " bytes of RGBA";
    return false;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    return false;
  }
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  if (!out) {
    error = "cannot write '" + path + "': write failed";
    return false;
  }
  return true;
}

}  // namespace evograsp::render
