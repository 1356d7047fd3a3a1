#include "core/io/MeshText.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace evograsp::io {

namespace {
bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
}  // namespace

TextCursor::TextCursor(std::string_view text, std::size_t offset, long line)
    : text_(text), at_(std::min(offset, text.size())), line_(line) {}

std::string_view TextCursor::token(bool same_line) {
  while (at_ < text_.size()) {
    const char c = text_[at_];
    if (c == '\n') {
      if (same_line) return {};
      ++line_;
      ++at_;
    } else if (isSpace(c)) {
      ++at_;
    } else if (c == '#') {
      while (at_ < text_.size() && text_[at_] != '\n') ++at_;
    } else {
      break;
    }
  }
  const std::size_t begin = at_;
  while (at_ < text_.size() && !isSpace(text_[at_]) && text_[at_] != '\n') ++at_;
  return text_.substr(begin, at_ - begin);
}

void TextCursor::skipLine() {
  while (at_ < text_.size() && text_[at_] != '\n') ++at_;
}

bool TextCursor::nextDataLine() {
  skipLine();
  while (at_ < text_.size()) {
    ++at_;  // the '\n'
    ++line_;
    std::size_t k = at_;
    while (k < text_.size() && isSpace(text_[k])) ++k;
    if (k < text_.size() && text_[k] != '\n' && text_[k] != '#') return true;
    at_ = k;
    skipLine();
  }
  return false;
}

namespace {
// Up to `max_digits` decimal digits from `at` (the rest of a digit run is skipped), with how
// many were read; 18 digits always fit.
std::uint64_t digitRun(std::string_view s, std::size_t& at, unsigned max_digits, unsigned& read) {
  std::uint64_t value = 0;
  read = 0;
  for (; at < s.size() && s[at] >= '0' && s[at] <= '9'; ++at)
    if (read < max_digits) {
      value = value * 10 + static_cast<std::uint64_t>(s[at] - '0');
      ++read;
    }
  return value;
}

// 10^-k for the fraction digits, the table assimp's fast_atof multiplies by.
constexpr double kFractionScale[16] = {0.0,  1e-1, 1e-2,  1e-3,  1e-4,  1e-5,  1e-6,  1e-7,
                                       1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15};
}  // namespace

std::optional<double> parseCoordinate(std::string_view token) {
  // [sign] digits [. digits] [e|E [sign] digits], computed as assimp's fast_atof computes it
  // (integer part and fraction rounded to float apart, then the power of ten in float), so
  // that a mesh parsed here is bit-identical to the one assimp gave before.
  std::size_t at = 0;
  const bool negative = at < token.size() && token[at] == '-';
  if (at < token.size() && (token[at] == '-' || token[at] == '+')) ++at;
  const std::size_t int_begin = at;
  unsigned int_digits = 0;
  const std::uint64_t integer = digitRun(token, at, 18, int_digits);
  if (at - int_begin > 18) return std::nullopt;  // beyond any coordinate a body can have
  float value = static_cast<float>(integer);
  bool any_digit = int_digits > 0;
  if (at < token.size() && token[at] == '.') {
    ++at;
    unsigned fraction_digits = 0;
    const std::uint64_t fraction = digitRun(token, at, 15, fraction_digits);
    value += static_cast<float>(static_cast<double>(fraction) * kFractionScale[fraction_digits]);
    any_digit = any_digit || fraction_digits > 0;
  }
  if (!any_digit) return std::nullopt;
  if (at < token.size() && (token[at] == 'e' || token[at] == 'E')) {
    ++at;
    const bool negative_exponent = at < token.size() && token[at] == '-';
    if (at < token.size() && (token[at] == '-' || token[at] == '+')) ++at;
    unsigned exponent_digits = 0;
    const std::uint64_t exponent = digitRun(token, at, 4, exponent_digits);
    if (exponent_digits == 0) return std::nullopt;
    const float e = static_cast<float>(exponent);
    value *= std::pow(10.0f, negative_exponent ? -e : e);
  }
  if (at != token.size() || !std::isfinite(value)) return std::nullopt;
  return static_cast<double>(negative ? -value : value);
}

std::optional<long long> parseWhole(std::string_view token, long long lo, long long hi) {
  std::size_t k = 0;
  const bool negative = !token.empty() && token[0] == '-';
  if (!token.empty() && (token[0] == '-' || token[0] == '+')) ++k;
  if (k == token.size()) return std::nullopt;
  // Stops before the value could pass 2^62 (checked ahead of the multiplication, which must
  // not overflow); every range asked for lies well inside.
  constexpr long long kCap = 1LL << 62;
  long long value = 0;
  for (; k < token.size(); ++k) {
    if (token[k] < '0' || token[k] > '9') return std::nullopt;
    const int digit = token[k] - '0';
    if (value > (kCap - digit) / 10) return std::nullopt;
    value = value * 10 + digit;
  }
  if (negative) value = -value;
  if (value < lo || value > hi) return std::nullopt;
  return value;
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMax = 40;
  if (token.size() <= kMax) return "'" + std::string(token) + "'";
  return "'" + std::string(token.substr(0, kMax)) + "...'";
}

}  // namespace evograsp::io
