#include "core/random/Random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace evograsp {
namespace {

// An independent, direct reading of L'Ecuyer's combined generator with the Bays-Durham
// shuffle: products computed in 64-bit arithmetic instead of Schrage's decomposition.
class DirectLEcuyer {
 public:
  explicit DirectLEcuyer(std::uint64_t seed) {
    s1_ = 1 + static_cast<std::int64_t>(seed % (2147483563 - 1));
    s2_ = s1_;
    for (int j = 39; j >= 0; --j) {
      s1_ = (40014 * s1_) % 2147483563;
      if (j < 32) table_[j] = s1_;
    }
    y_ = table_[0];
  }
  double next() {
    s1_ = (40014 * s1_) % 2147483563;
    s2_ = (40692 * s2_) % 2147483399;
    const auto j = static_cast<int>(y_ / (1 + (2147483563 - 1) / 32));
    y_ = table_[j] - s2_;
    table_[j] = s1_;
    if (y_ < 1) y_ += 2147483563 - 1;
    return static_cast<double>(y_) / 2147483563.0;
  }

 private:
  std::int64_t s1_, s2_, y_, table_[32];
};

TEST(LEcuyerShuffle, MatchesADirectImplementation) {
  for (std::uint64_t seed : {1ull, 42ull, 123456789ull, 0xFFFFFFFFFFFFull}) {
    LEcuyerShuffle g(seed);
    DirectLEcuyer ref(seed);
    for (int i = 0; i < 100000; ++i) ASSERT_EQ(g.next(), ref.next()) << "seed " << seed << " i " << i;
  }
}

TEST(LEcuyerShuffle, OutputIsStrictlyInsideTheUnitIntervalWithMeanHalf) {
  LEcuyerShuffle g(7);
  double sum = 0, sum2 = 0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    const double u = g.next();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 2e-3);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12.0, 1e-3);
}

TEST(Rng, SeedsAndStreamsAreReproducibleAndDistinct) {
  for (RandomKind kind : {RandomKind::LEcuyer, RandomKind::Xoshiro}) {
    Rng a(5, kind), b(5, kind), c(6, kind);
    bool differs = false;
    for (int i = 0; i < 100; ++i) {
      const double x = a.uniform();
      EXPECT_EQ(x, b.uniform());
      differs |= x != c.uniform();
    }
    EXPECT_TRUE(differs);
    std::set<double> firsts;
    for (int task = 0; task < 100; ++task) firsts.insert(Rng::stream(9, kind, 3, task).uniform());
    EXPECT_EQ(firsts.size(), 100u);
  }
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(3);
  double sum = 0, sum2 = 0;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

}  // namespace
}  // namespace evograsp
