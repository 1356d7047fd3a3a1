#include "core/planners/GeneticOperators.h"

#include <algorithm>
#include <numeric>

#include "core/Errors.h"

namespace evograsp {

namespace {
// Rejection loops end with probability 1 (the parents are feasible, so a positive share of
// every proposal interval is); the cap only guards against a range of zero width and NaNs.
constexpr int kMaxRedraws = 100000;

double clamp(double y, double lo, double hi) { return std::min(std::max(y, lo), hi); }
}  // namespace

double blendCrossoverGene(double x1, double x2, double lo, double hi, double alpha,
                          BlxSampling sampling, Rng& rng) {
  const double c_min = std::min(x1, x2), c_max = std::max(x1, x2);
  const double extent = alpha * (c_max - c_min);
  const double y_min = c_min - extent, y_max = c_max + extent;  // eqs. 3.5a, 3.5b
  const double centre = 0.5 * (x1 + x2);                        // eq. 3.9a
  const double yc_min = std::max(y_min, lo), yc_max = std::min(y_max, hi);  // eq. 3.7
  const auto halves = [&](double a, double b) {  // eqs. 3.8, 3.11a, 3.13
    const double u1 = rng.uniform(), u2 = rng.uniform();
    return u2 >= 0.5 ? a + u1 * (centre - a) : centre + u1 * (b - centre);
  };
  switch (sampling) {
    case BlxSampling::Type1:
      for (int i = 0; i < kMaxRedraws; ++i) {
        const double y = y_min + rng.uniform() * (y_max - y_min);
        if (y >= lo && y <= hi) return y;
      }
      return clamp(centre, lo, hi);
    case BlxSampling::Type2:
      return yc_min + rng.uniform() * (yc_max - yc_min);
    case BlxSampling::Type3:
      return halves(yc_min, yc_max);
    case BlxSampling::Type4:
      return clamp(y_min + rng.uniform() * (y_max - y_min), lo, hi);
    case BlxSampling::Type5:
      return clamp(halves(y_min, y_max), lo, hi);
    case BlxSampling::Type6:
      for (int i = 0; i < kMaxRedraws; ++i) {
        const double y = halves(y_min, y_max);
        if (y >= lo && y <= hi) return y;
      }
      return clamp(centre, lo, hi);
  }
  return clamp(centre, lo, hi);
}

double gaussianMutationGene(double x, double lo, double hi, double k_sigma,
                            MutationSampling sampling, Rng& rng) {
  const double sigma = k_sigma * (hi - lo);
  if (sampling == MutationSampling::Truncate) return clamp(x + sigma * rng.normal(), lo, hi);
  for (int i = 0; i < kMaxRedraws; ++i) {
    const double y = x + sigma * rng.normal();
    if (y >= lo && y <= hi) return y;
  }
  return clamp(x, lo, hi);
}

void tournamentSelectionWithoutReplacement(const std::vector<double>& energies,
                                           int tournament_size, Rng& rng,
                                           std::vector<int>& mating_pool,
                                           std::vector<int>* plays) {
  const auto n = energies.size();
  const auto ts = static_cast<std::size_t>(tournament_size);
  if (tournament_size < 1 || n % ts != 0)
    throw InvalidArgument("tournament selection: population of " + std::to_string(n) +
                          " is not divisible by the tournament size " +
                          std::to_string(tournament_size));
  mating_pool.clear();
  if (plays) plays->assign(n, 0);
  std::vector<int> order(n);
  for (std::size_t pass = 0; pass < ts; ++pass) {
    std::iota(order.begin(), order.end(), 0);
    // Fisher–Yates with our generator, so the run depends on the seed alone.
    for (std::size_t i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
    for (std::size_t g = 0; g < n; g += ts) {
      int winner = order[g];
      if (plays)
        for (std::size_t k = 0; k < ts; ++k) ++(*plays)[static_cast<std::size_t>(order[g + k])];
      for (std::size_t k = 1; k < ts; ++k) {
        const int challenger = order[g + k];
        if (energies[static_cast<std::size_t>(challenger)] <
            energies[static_cast<std::size_t>(winner)])
          winner = challenger;
      }
      mating_pool.push_back(winner);
    }
  }
}

BlxSampling parseBlxSampling(int type) {
  if (type < 1 || type > 6)
    throw InvalidArgument("BLX sampling type must be 1..6, got " + std::to_string(type));
  return static_cast<BlxSampling>(type);
}

MutationSampling parseMutationSampling(const std::string& name) {
  if (name == "repeat" || name == "repetition") return MutationSampling::Repeat;
  if (name == "truncate" || name == "truncation") return MutationSampling::Truncate;
  throw InvalidArgument("mutation method must be 'repeat' or 'truncate', got '" + name + "'");
}

const char* toString(MutationSampling sampling) {
  return sampling == MutationSampling::Repeat ? "repeat" : "truncate";
}

}  // namespace evograsp
