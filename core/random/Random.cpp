#include "core/random/Random.h"

#include <cmath>

namespace evograsp {

namespace {
constexpr std::int64_t kM1 = 2147483563, kA1 = 40014, kQ1 = 53668, kR1 = 12211;
constexpr std::int64_t kM2 = 2147483399, kA2 = 40692, kQ2 = 52774, kR2 = 3791;
constexpr std::int64_t kDiv = 1 + (kM1 - 1) / 32;

// Schrage's method: a·s mod m without overflow in 32-bit-style arithmetic, as published.
std::int64_t step(std::int64_t s, std::int64_t a, std::int64_t q, std::int64_t r, std::int64_t m) {
  const std::int64_t k = s / q;
  s = a * (s - k * q) - k * r;
  return s < 0 ? s + m : s;
}
}  // namespace

LEcuyerShuffle::LEcuyerShuffle(std::uint64_t seed) {
  s1_ = 1 + static_cast<std::int64_t>(seed % static_cast<std::uint64_t>(kM1 - 1));
  s2_ = s1_;
  // Warm up, then fill the shuffle table (8 discarded values, as in the published set-up).
  for (int j = kTable + 7; j >= 0; --j) {
    s1_ = step(s1_, kA1, kQ1, kR1, kM1);
    if (j < kTable) table_[j] = s1_;
  }
  y_ = table_[0];
}

double LEcuyerShuffle::next() {
  s1_ = step(s1_, kA1, kQ1, kR1, kM1);
  s2_ = step(s2_, kA2, kQ2, kR2, kM2);
  const auto j = static_cast<int>(y_ / kDiv);
  y_ = table_[j] - s2_;
  table_[j] = s1_;
  if (y_ < 1) y_ += kM1 - 1;
  // y_ ∈ [1, m1 − 1], so the quotient is strictly inside (0, 1).
  return static_cast<double>(y_) / static_cast<double>(kM1);
}

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return mix(mix(mix(seed) ^ a) ^ b);
}

Xoshiro256::Xoshiro256(std::uint64_t seed) {
  for (int i = 0; i < 4; ++i) s_[i] = mixSeed(seed, static_cast<std::uint64_t>(i));
}

std::uint64_t Xoshiro256::nextBits() {
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

Rng::Rng(std::uint64_t seed, RandomKind kind) : kind_(kind), lecuyer_(seed), xoshiro_(seed) {}

std::uint64_t Rng::below(std::uint64_t n) {
  const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
  return k < n ? k : n - 1;
}

double Rng::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

}  // namespace evograsp
