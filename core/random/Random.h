#pragma once

#include <cstdint>

namespace evograsp {

// The generator the thesis used: L'Ecuyer's combination of two multiplicative congruential
// generators (moduli 2147483563 and 2147483399) with a Bays-Durham shuffle of 32 entries,
// period about 2.3·10^18. Written from the published algorithm (L'Ecuyer, CACM 31, 1988; the
// shuffle as described with it in Numerical Recipes' ran2). Output in (0, 1), never 0 or 1.
class LEcuyerShuffle {
 public:
  explicit LEcuyerShuffle(std::uint64_t seed = 1);
  double next();

 private:
  static constexpr int kTable = 32;
  std::int64_t s1_, s2_, y_;
  std::int64_t table_[kTable];
};

// xoshiro256** (Blackman and Vigna): the fast modern alternative. Output in [0, 1).
class Xoshiro256 {
 public:
  explicit Xoshiro256(std::uint64_t seed = 1);
  std::uint64_t nextBits();
  double next() { return static_cast<double>(nextBits() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t s_[4];
};

enum class RandomKind { LEcuyer, Xoshiro };

// SplitMix64's finaliser: turns related integers (seed, generation, index) into unrelated
// 64-bit seeds, so independent streams can be handed to parallel tasks.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t a = 0, std::uint64_t b = 0);

// The planners' random source: one of the two generators, uniform and Gaussian draws. A plain
// value (no virtual dispatch, no allocation); copy it to fork the sequence.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1, RandomKind kind = RandomKind::LEcuyer);

  // An independent stream for task (a, b) of a run seeded with `seed`.
  static Rng stream(std::uint64_t seed, RandomKind kind, std::uint64_t a, std::uint64_t b) {
    return Rng(mixSeed(seed, a + 1, b + 1), kind);
  }

  double uniform() { return kind_ == RandomKind::LEcuyer ? lecuyer_.next() : xoshiro_.next(); }
  double uniform(double lo, double hi) { return lo + uniform() * (hi - lo); }
  // Uniform integer in [0, n), n > 0.
  std::uint64_t below(std::uint64_t n);
  bool flip(double probability) { return uniform() < probability; }
  // Standard normal (Marsaglia's polar method; the spare is kept, so draws come in pairs).
  double normal();
  RandomKind kind() const { return kind_; }

 private:
  RandomKind kind_;
  LEcuyerShuffle lecuyer_;
  Xoshiro256 xoshiro_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace evograsp
