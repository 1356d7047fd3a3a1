#include "core/cache/ContentHash.h"

#include <cstring>

namespace evograsp {

namespace {

constexpr std::uint64_t kMulA = 0x9e3779b97f4a7c15ull;
constexpr std::uint64_t kMulB = 0xc2b2ae3d27d4eb4full;

std::uint64_t rotl(std::uint64_t x, int r) {
  return (x << r) | (x >> (64 - r));
}

// splitmix64's finaliser: every input bit reaches every output bit.
std::uint64_t avalanche(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

void ContentHash::bytes(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  length_ += size;
  std::uint64_t a = a_, b = b_;
  std::size_t i = 0;
  for (; i + 8 <= size; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    a = rotl(a ^ (w * kMulA), 29) * kMulB;
    b = rotl(b ^ (w * kMulB), 31) * kMulA + 0x632be59bd9b4e019ull;
  }
  if (i < size) {
    std::uint64_t w = 0;
    std::memcpy(&w, p + i, size - i);
    w ^= static_cast<std::uint64_t>(size - i) << 56;
    a = rotl(a ^ (w * kMulA), 29) * kMulB;
    b = rotl(b ^ (w * kMulB), 31) * kMulA + 0x632be59bd9b4e019ull;
  }
  a_ = a;
  b_ = b;
}

ContentHash::Digest ContentHash::digest() const {
  return {avalanche(a_ ^ length_), avalanche(b_ + rotl(length_, 17) + a_)};
}

std::string ContentHash::Digest::hex() const {
  static const char* kDigits = "0123456789abcdef";
  std::string s(32, '0');
  for (int i = 0; i < 16; ++i) {
    s[static_cast<std::size_t>(15 - i)] = kDigits[(hi >> (4 * i)) & 15];
    s[static_cast<std::size_t>(31 - i)] = kDigits[(lo >> (4 * i)) & 15];
  }
  return s;
}

}  // namespace evograsp
