#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "core/Errors.h"

namespace evograsp {

// Types whose object representation is their value: trivially copyable ones, and fixed-size
// Eigen vectors and the plain structs of them (standard layout, trivially destructible, no
// pointers), which Eigen does not declare trivially copyable but which hold only their
// coefficients.
template <class T>
inline constexpr bool kPlainBytes = std::is_trivially_copyable_v<T> ||
                                    (std::is_standard_layout_v<T> &&
                                     std::is_trivially_destructible_v<T>);

// A byte image that does not match what wrote it (truncated, corrupt, another format). The
// build cache catches it and rebuilds; it never reaches a user as a failure.
class CacheFormatError : public Error {
 public:
  using Error::Error;
};

// Appends trivially copyable values and arrays of them, in host byte order: cache files are
// read back only on the machine (and build) that wrote them, which the format version and the
// header's byte-order mark check. Each item is padded to 8 bytes, so that in an image that
// starts 8-aligned (a mapped file) every array is aligned for its elements and is copied out
// in one pass.
class ByteWriter {
 public:
  template <class T>
  void value(const T& x) {
    static_assert(kPlainBytes<T>);
    const auto* p = reinterpret_cast<const std::uint8_t*>(&x);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
    pad();
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(kPlainBytes<T>);
    value(static_cast<std::uint64_t>(v.size()));
    const auto* p = reinterpret_cast<const std::uint8_t*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
    pad();
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  void pad() { bytes_.resize((bytes_.size() + 7) / 8 * 8, 0); }
  std::vector<std::uint8_t> bytes_;
};

// Reads what ByteWriter wrote. Every read is bounds-checked against the image and every array
// length against what is left, so a damaged image throws CacheFormatError instead of reading
// past its end or allocating a claimed billion elements.
class ByteReader {
 public:
  // `data` must be 8-aligned.
  ByteReader(const std::uint8_t* data, std::size_t size) : at_(data), end_(data + size) {}

  template <class T>
  T value() {
    static_assert(kPlainBytes<T>);
    need(sizeof(T));
    T x;
    std::memcpy(static_cast<void*>(&x), at_, sizeof(T));
    skip(sizeof(T));
    return x;
  }
  template <class T>
  void array(std::vector<T>& v) {
    static_assert(kPlainBytes<T>);
    static_assert(alignof(T) <= 8);
    const auto n = value<std::uint64_t>();
    if (n > remaining() / sizeof(T)) fail("array longer than the image");
    // Aligned (see ByteWriter), so the range constructor copies without zero-filling first.
    const T* first = reinterpret_cast<const T*>(at_);
    v.assign(first, first + n);
    skip(static_cast<std::size_t>(n) * sizeof(T));
  }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - at_); }
  [[noreturn]] static void fail(const std::string& what) { throw CacheFormatError(what); }

 private:
  void need(std::size_t n) const {
    if (n > remaining()) fail("image ends early");
  }
  void skip(std::size_t n) {
    const std::size_t padded = (n + 7) / 8 * 8;
    at_ += padded <= remaining() ? padded : remaining();
  }
  const std::uint8_t* at_;
  const std::uint8_t* end_;
};

}  // namespace evograsp
