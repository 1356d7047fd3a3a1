#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "core/cache/ByteStream.h"

namespace evograsp {

// A 128-bit content hash for cache keys and payload checks: two independent 64-bit lanes, each
// a multiply-rotate hash over 8-byte words with a final avalanche. Fast (several GB/s), so a
// warm load can check a 100 MB payload; not cryptographic (the cache guards against accidents,
// and each file still names its own key).
class ContentHash {
 public:
  void bytes(const void* data, std::size_t size);
  template <class T>
  void value(const T& x) {
    static_assert(kPlainBytes<T>);
    bytes(&x, sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(kPlainBytes<T>);
    value(static_cast<std::uint64_t>(v.size()));
    bytes(v.data(), v.size() * sizeof(T));
  }
  void text(const std::string& s) {
    value(static_cast<std::uint64_t>(s.size()));
    bytes(s.data(), s.size());
  }

  struct Digest {
    std::uint64_t lo = 0, hi = 0;
    bool operator==(const Digest& o) const { return lo == o.lo && hi == o.hi; }
    bool operator!=(const Digest& o) const { return !(*this == o); }
    std::string hex() const;
  };
  Digest digest() const;

 private:
  std::uint64_t a_ = 0x243f6a8885a308d3ull;
  std::uint64_t b_ = 0x13198a2e03707344ull;
  std::uint64_t length_ = 0;
};

}  // namespace evograsp
