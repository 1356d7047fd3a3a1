// The GA's operators against the statistics the thesis shows (Figs. 3.4 and 3.5).
#include "core/planners/GeneticOperators.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

#include "core/Errors.h"

namespace evograsp {
namespace {

constexpr int kBins = 20;

// Offspring of BLX-0.5 from parents uniform in [0, 1], as in Fig. 3.4: a histogram, plus the
// mass sitting exactly on the bounds.
struct Shape {
  std::array<double, kBins> density{};
  double at_bounds = 0;
  double centre() const { return (density[9] + density[10]) / 2; }
  double edge() const { return (density[0] + density[kBins - 1]) / 2; }
};

Shape blxShape(BlxSampling type, double alpha = 0.5) {
  Rng rng(11);
  Shape s;
  const int n = 400000;
  for (int i = 0; i < n; ++i) {
    const double x1 = rng.uniform(), x2 = rng.uniform();
    const double y = blendCrossoverGene(x1, x2, 0.0, 1.0, alpha, type, rng);
    EXPECT_GE(y, 0.0);
    EXPECT_LE(y, 1.0);
    if (y == 0.0 || y == 1.0) s.at_bounds += 1.0 / n;
    s.density[std::min(kBins - 1, static_cast<int>(y * kBins))] += double(kBins) / n;
  }
  return s;
}

TEST(BlendCrossover, EverySamplingTypeStaysInRange) {
  Rng rng(1);
  for (int t = 1; t <= 6; ++t)
    for (int i = 0; i < 20000; ++i) {
      const double x1 = rng.uniform(-3, 5), x2 = rng.uniform(-3, 5);
      const double y = blendCrossoverGene(x1, x2, -3, 5, 0.5, parseBlxSampling(t), rng);
      ASSERT_GE(y, -3);
      ASSERT_LE(y, 5);
    }
}

TEST(BlendCrossover, Types126AreBiasedToTheCentre) {
  for (BlxSampling t : {BlxSampling::Type1, BlxSampling::Type2, BlxSampling::Type6}) {
    const Shape s = blxShape(t);
    // Fig. 3.4: density ≈ 1.19 in the middle, ≈ 0.6 at the edges of the range.
    EXPECT_GT(s.centre(), 1.12) << "type " << int(t);
    EXPECT_LT(s.edge(), 0.75) << "type " << int(t);
    EXPECT_EQ(s.at_bounds, 0.0) << "type " << int(t);
  }
}

TEST(BlendCrossover, Types45PileMassOnTheBounds) {
  for (BlxSampling t : {BlxSampling::Type4, BlxSampling::Type5}) {
    const Shape s = blxShape(t);
    EXPECT_GT(s.at_bounds, 0.05) << "type " << int(t);
    // Away from the bounds they are lower than type 1 in the middle (the mass went to the ends).
    EXPECT_LT(s.centre(), blxShape(BlxSampling::Type1).centre()) << "type " << int(t);
  }
}

TEST(BlendCrossover, Type3IsFlatter) {
  const Shape t3 = blxShape(BlxSampling::Type3), t1 = blxShape(BlxSampling::Type1);
  EXPECT_LT(t3.centre() / t3.edge(), 0.95 * t1.centre() / t1.edge());
  EXPECT_LT(t3.centre(), t1.centre() - 0.03);
  EXPECT_EQ(t3.at_bounds, 0.0);
}

TEST(BlendCrossover, AlphaWidensTheSpread) {
  // BLX-0 never leaves the parents' interval; a larger α reaches the edges more often.
  EXPECT_LT(blxShape(BlxSampling::Type1, 0.0).edge(), blxShape(BlxSampling::Type1, 0.25).edge());
  EXPECT_LT(blxShape(BlxSampling::Type1, 0.25).edge(), blxShape(BlxSampling::Type1, 0.5).edge());
  Rng rng(2);
  for (int i = 0; i < 10000; ++i) {
    const double y = blendCrossoverGene(0.3, 0.6, 0, 1, 0.0, BlxSampling::Type1, rng);
    ASSERT_GE(y, 0.3);
    ASSERT_LE(y, 0.6);
  }
}

TEST(GaussianMutation, RepetitionNeverLeavesTheRangeTruncationPilesAtBounds) {
  Rng rng(4);
  int repeat_at_bounds = 0, truncate_at_bounds = 0;
  double spread = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = rng.uniform(0, 10);
    const double r = gaussianMutationGene(x, 0, 10, 0.2, MutationSampling::Repeat, rng);
    const double t = gaussianMutationGene(x, 0, 10, 0.2, MutationSampling::Truncate, rng);
    ASSERT_GE(r, 0);
    ASSERT_LE(r, 10);
    ASSERT_GE(t, 0);
    ASSERT_LE(t, 10);
    repeat_at_bounds += (r == 0 || r == 10);
    truncate_at_bounds += (t == 0 || t == 10);
    spread += std::abs(r - x);
  }
  EXPECT_EQ(repeat_at_bounds, 0);
  EXPECT_GT(truncate_at_bounds, 10000);  // σ = 2 on a width of 10: a large share clamps
  EXPECT_GT(spread / 100000, 1.0);       // mean |N(0, 2)| ≈ 1.6, less near the bounds
}

TEST(TournamentSelection, EveryIndividualPlaysExactlyTsTournaments) {
  Rng rng(8);
  std::vector<double> energies(102);
  for (std::size_t i = 0; i < energies.size(); ++i) energies[i] = rng.uniform();
  const auto best = std::min_element(energies.begin(), energies.end()) - energies.begin();
  const auto worst = std::max_element(energies.begin(), energies.end()) - energies.begin();
  for (int ts : {1, 2, 3, 6}) {
    for (int round = 0; round < 20; ++round) {
      std::vector<int> pool, plays;
      tournamentSelectionWithoutReplacement(energies, ts, rng, pool, &plays);
      ASSERT_EQ(pool.size(), energies.size());
      for (int p : plays) ASSERT_EQ(p, ts);
      EXPECT_EQ(std::count(pool.begin(), pool.end(), best), ts);  // the best wins every game
      if (ts > 1) {
        EXPECT_EQ(std::count(pool.begin(), pool.end(), worst), 0);
      }
    }
  }
  std::vector<int> pool;
  EXPECT_THROW(tournamentSelectionWithoutReplacement(std::vector<double>(5, 0.0), 2, rng, pool),
               InvalidArgument);
}

TEST(GeneticOperators, ParsingRefusesUnknownNames) {
  EXPECT_THROW(parseBlxSampling(0), InvalidArgument);
  EXPECT_THROW(parseBlxSampling(7), InvalidArgument);
  EXPECT_EQ(parseMutationSampling("truncate"), MutationSampling::Truncate);
  EXPECT_THROW(parseMutationSampling("clip"), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
