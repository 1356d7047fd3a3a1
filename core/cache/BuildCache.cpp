#include "core/cache/BuildCache.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <ostream>
#include <system_error>

namespace evograsp {

namespace fs = std::filesystem;

namespace {

constexpr std::array<char, 16> kMagic = {'E', 'V', 'O', 'G', 'R', 'A',  'S',  'P',
                                         'C', 'A', 'C', 'H', 'E', '\0', '\r', '\n'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;

struct Header {
  std::array<char, 16> magic = kMagic;
  std::uint32_t version = BuildCache::kFormatVersion;
  std::uint32_t byte_order = kByteOrderMark;
  std::uint64_t key_lo = 0, key_hi = 0;
  std::uint64_t payload_size = 0;
  std::uint64_t payload_lo = 0, payload_hi = 0;
};
static_assert(sizeof(Header) == 64);

ContentHash::Digest hashOf(const std::vector<std::uint8_t>& payload) {
  ContentHash h;
  h.bytes(payload.data(), payload.size());
  return h.digest();
}

}  // namespace

BuildCache::BuildCache(fs::path directory, std::ostream* notes)
    : directory_(std::move(directory)), notes_(notes) {}

fs::path BuildCache::defaultDirectory() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "evograsp";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "evograsp";
  return {};
}

fs::path BuildCache::fileFor(const std::string& kind, const ContentHash::Digest& key) const {
  return directory_ / (kind + "-" + key.hex() + ".bin");
}

void BuildCache::note(const std::string& message) const {
  // One write, so that notes of concurrent loads (compare) do not interleave.
  if (notes_) *notes_ << ("cache: " + message + "\n") << std::flush;
}

CacheImage& CacheImage::operator=(CacheImage&& other) noexcept {
  std::swap(map_, other.map_);
  std::swap(size_, other.size_);
  std::swap(offset_, other.offset_);
  return *this;
}

CacheImage::~CacheImage() {
  if (map_) ::munmap(map_, size_);
}

std::optional<CacheImage> BuildCache::load(const std::string& kind,
                                           const ContentHash::Digest& key) const {
  if (!enabled()) return std::nullopt;
  const fs::path file = fileFor(kind, key);
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;  // a plain miss
  const auto stale = [&](const std::string& why) -> std::optional<CacheImage> {
    note(file.string() + ": " + why + "; rebuilding");
    return std::nullopt;
  };
  struct stat st {};
  const bool stat_ok = ::fstat(fd, &st) == 0;
  const auto size = stat_ok ? static_cast<std::size_t>(st.st_size) : 0;
  if (!stat_ok || size < sizeof(Header)) {
    ::close(fd);
    return stale("shorter than its header");
  }
  CacheImage image;
  // Populated up front: one pass over the file instead of a page fault per page.
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return stale("cannot be mapped");
  image.map_ = map;
  image.size_ = size;
  image.offset_ = sizeof(Header);
  Header h;
  std::memcpy(&h, map, sizeof h);
  if (h.magic != kMagic) return stale("not an EvoGrasp cache file");
  if (h.byte_order != kByteOrderMark) return stale("written with another byte order");
  if (h.version != kFormatVersion)
    return stale("format version " + std::to_string(h.version) + ", expected " +
                 std::to_string(kFormatVersion));
  if (h.key_lo != key.lo || h.key_hi != key.hi) return stale("holds another key");
  if (h.payload_size != size - sizeof(Header))
    return stale("size " + std::to_string(size) + " does not match its header (truncated?)");
  ContentHash hash;
  hash.bytes(image.data(), image.size());
  const ContentHash::Digest digest = hash.digest();
  if (digest.lo != h.payload_lo || digest.hi != h.payload_hi)
    return stale("payload hash mismatch (corrupt)");
  return image;
}

void BuildCache::store(const std::string& kind, const ContentHash::Digest& key,
                       const std::vector<std::uint8_t>& payload) const {
  if (!enabled()) return;
  static std::atomic<unsigned> counter{0};
  const fs::path file = fileFor(kind, key);
  // Unique per process and call, in the same directory so the rename cannot cross devices.
  const fs::path temp = file.string() + ".tmp." + std::to_string(::getpid()) + "." +
                        std::to_string(counter.fetch_add(1));
  std::error_code ec;
  fs::create_directories(directory_, ec);
  if (ec) {
    note("cannot create " + directory_.string() + ": " + ec.message() + "; not caching");
    return;
  }
  Header h;
  h.key_lo = key.lo;
  h.key_hi = key.hi;
  h.payload_size = payload.size();
  const ContentHash::Digest digest = hashOf(payload);
  h.payload_lo = digest.lo;
  h.payload_hi = digest.hi;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(reinterpret_cast<const char*>(payload.data()),
              static_cast<std::streamsize>(payload.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      note("cannot write " + temp.string() + "; not caching");
      return;
    }
  }
  fs::rename(temp, file, ec);
  if (ec) {
    fs::remove(temp, ec);
    note("cannot rename into " + file.string() + "; not caching");
  }
}

void BuildCache::reject(const std::string& kind, const ContentHash::Digest& key,
                        const std::string& why) const {
  const fs::path file = fileFor(kind, key);
  note(file.string() + ": " + why + "; rebuilding");
  std::error_code ec;
  fs::remove(file, ec);
}

}  // namespace evograsp
