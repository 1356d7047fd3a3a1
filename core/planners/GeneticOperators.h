#pragma once

#include <string>
#include <vector>

#include "core/random/Random.h"

namespace evograsp {

// The six ways of the thesis (section 3.3, eqs. 3.4–3.14) to draw a BLX-α child gene inside the
// feasible range [lo, hi]:
//   1 repeat the draw from [y_min, y_max] until it is feasible;
//   2 draw from [y_min, y_max] clipped to the range;
//   3 pick the lower or upper half around the parents' centre (p = ½ each), clipped bounds;
//   4 draw from [y_min, y_max], then clamp the child to the range;
//   5 as 3 with unclipped bounds, then clamp the child;
//   6 as 5, repeating until feasible instead of clamping.
enum class BlxSampling { Type1 = 1, Type2, Type3, Type4, Type5, Type6 };

// Child gene of parents x1, x2 (either order) by BLX-α: the interval [min − αI, max + αI].
double blendCrossoverGene(double x1, double x2, double lo, double hi, double alpha,
                          BlxSampling sampling, Rng& rng);

// Gaussian mutation (eq. 3.2): x + N(0, σ), σ = K_σ · (hi − lo). Repetition redraws until the
// result is feasible; truncation clamps it (and so piles mass on the bounds, Fig. 3.5).
enum class MutationSampling { Repeat, Truncate };
double gaussianMutationGene(double x, double lo, double hi, double k_sigma,
                            MutationSampling sampling, Rng& rng);

// Tournament selection without replacement (TSWOR): `tournament_size` passes over a fresh
// random permutation of the population; each consecutive group of `tournament_size`
// individuals sends its best (lowest energy; the first on ties) to the mating pool. So every
// individual plays exactly `tournament_size` tournaments and the best has exactly that many
// copies. Requires energies.size() divisible by tournament_size.
// `plays`, when given, receives how many tournaments each individual entered.
void tournamentSelectionWithoutReplacement(const std::vector<double>& energies,
                                           int tournament_size, Rng& rng,
                                           std::vector<int>& mating_pool,
                                           std::vector<int>* plays = nullptr);

BlxSampling parseBlxSampling(int type);  // throws InvalidArgument outside 1..6
MutationSampling parseMutationSampling(const std::string& name);  // "repeat" | "truncate"
const char* toString(MutationSampling sampling);

}  // namespace evograsp
