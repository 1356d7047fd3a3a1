#pragma once

#include <cstdint>

#include "core/planners/GeneticOperators.h"
#include "core/planners/Objective.h"
#include "core/planners/PlanTypes.h"
#include "core/planners/Planner.h"

namespace evograsp {

// The thesis's run length (chapter 4): the GA's budget when no other limit is given.
constexpr long kThesisGenerations = 5000;

// The thesis's tuned defaults (Table 3.1 operators, chapter 4 parameters).
struct GeneticParameters {
  int population = 100;  // n, even; the population holds n + 2 with the two elitists
  double crossover_probability = 0.8;
  double mutation_probability = 0.1;
  double alpha = 0.5;  // BLX-α
  BlxSampling sampling = BlxSampling::Type1;
  MutationSampling mutation = MutationSampling::Repeat;
  double k_sigma = 0.2;
  int tournament_size = 2;
  std::size_t best_list_size = 20;
  double best_list_distance = 0.2;     // GraspIt!'s uniqueness distance
  long max_illegal_redraws = 10000;    // per child, then the parent is kept
  long max_initial_attempts = 100000;  // random draws per initial individual
  RandomKind random = RandomKind::LEcuyer;
  int threads = 1;  // <= 0: all hardware threads

  static constexpr int kElitists = 2;
};

// Throws InvalidArgument naming the parameter and what is required.
void validate(const GeneticParameters& parameters, const SearchSpace& space);

// Algorithm 1 of the thesis: n + 2 random legal individuals; each generation TSWOR fills the
// mating pool, consecutive pairs produce two children by BLX-α (probability p_c) and Gaussian
// mutation per gene (probability p_m); an illegal child is dropped and its step repeated; the
// two best individuals found so far join the next population; generational replacement.
//
// Each pair of children draws from its own random stream, derived from the seed, the
// generation and the pair index, and the pairs are evaluated in parallel: results do not
// depend on the thread count.
class GeneticPlanner final : public Planner {
 public:
  GeneticPlanner(const SearchSpace& space, Objective& objective, GeneticParameters parameters,
                 Termination termination, double object_max_radius);

  PlanResult run(std::uint64_t seed, PlanObserver* observer = nullptr,
                 const StopToken* stop = nullptr) override;

 private:
  const SearchSpace& space_;
  Objective& objective_;
  GeneticParameters parameters_;
  Termination termination_;
  double object_max_radius_;
};

}  // namespace evograsp
