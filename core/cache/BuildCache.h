#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/cache/ContentHash.h"

namespace evograsp {

// A cache file's payload, mapped read-only (8-aligned, as ByteReader wants). Files are only
// ever replaced by a rename, never rewritten in place, so the mapping stays whole.
class CacheImage {
 public:
  CacheImage() = default;
  CacheImage(CacheImage&& other) noexcept { *this = std::move(other); }
  CacheImage& operator=(CacheImage&& other) noexcept;
  CacheImage(const CacheImage&) = delete;
  CacheImage& operator=(const CacheImage&) = delete;
  ~CacheImage();

  const std::uint8_t* data() const { return static_cast<const std::uint8_t*>(map_) + offset_; }
  std::size_t size() const { return size_ - offset_; }

 private:
  friend class BuildCache;
  void* map_ = nullptr;
  std::size_t size_ = 0;    // of the mapping
  std::size_t offset_ = 0;  // where the payload starts
};

// The on-disk store of preprocessed data (distance fields and the like) that is slow to build
// and a pure function of its inputs. One file per entry, named by its kind and key (a content
// hash of everything the build reads), holding a header (magic, format version, byte order,
// key, payload size and hash) and the payload. A file that fails any check is rebuilt and
// replaced, with a note; a failed write is noted and otherwise ignored. Writes go to a
// temporary file renamed into place, so concurrent runs see a whole file or none.
class BuildCache {
 public:
  // Bumped whenever a cached structure, its byte image or the code that builds it changes:
  // files of another version are rebuilt.
  static constexpr std::uint32_t kFormatVersion = 2;

  // An empty directory disables the cache (every lookup misses, nothing is written). Notes (a
  // rebuilt damaged file, a failed write) go to `notes` when it is not null.
  explicit BuildCache(std::filesystem::path directory, std::ostream* notes = nullptr);

  // $XDG_CACHE_HOME/evograsp, else $HOME/.cache/evograsp; empty when neither is set.
  static std::filesystem::path defaultDirectory();

  bool enabled() const { return !directory_.empty(); }
  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path fileFor(const std::string& kind, const ContentHash::Digest& key) const;

  // The payload stored for (kind, key) once its header and hash check out; nullopt otherwise.
  std::optional<CacheImage> load(const std::string& kind, const ContentHash::Digest& key) const;
  // Best effort: a failure is noted, never thrown.
  void store(const std::string& kind, const ContentHash::Digest& key,
             const std::vector<std::uint8_t>& payload) const;
  // Reports a stored payload that passed the checks but could not be decoded, and removes it.
  void reject(const std::string& kind, const ContentHash::Digest& key,
              const std::string& why) const;

  void note(const std::string& message) const;

 private:
  std::filesystem::path directory_;
  std::ostream* notes_;
};

// `decode(data, size)` of the valid image the cache holds for (kind, key), else nullopt. A
// decode that throws CacheFormatError counts as a miss.
template <class T, class Decode>
std::optional<T> cachedLoad(const BuildCache* cache, const std::string& kind,
                            const ContentHash::Digest& key, Decode decode) {
  if (cache && cache->enabled()) {
    if (auto image = cache->load(kind, key)) {
      try {
        return decode(image->data(), image->size());
      } catch (const CacheFormatError& e) {
        cache->reject(kind, key, e.what());
      }
    }
  }
  return std::nullopt;
}

// `build()` or, when the cache holds a valid image for (kind, key), `decode(data, size)`; a fresh
// build is stored through `encode`. A decode that throws CacheFormatError counts as a miss.
template <class T, class Build, class Encode, class Decode>
T cachedBuild(const BuildCache* cache, const std::string& kind, const ContentHash::Digest& key,
              Build build, Encode encode, Decode decode) {
  if (std::optional<T> cached = cachedLoad<T>(cache, kind, key, decode)) return std::move(*cached);
  T built = build();
  if (cache && cache->enabled()) cache->store(kind, key, encode(built));
  return built;
}

}  // namespace evograsp
