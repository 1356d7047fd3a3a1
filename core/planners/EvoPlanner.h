#pragma once

#include <cstdint>

#include "core/planners/AnnealingPlanner.h"
#include "core/planners/Objective.h"
#include "core/planners/PlanTypes.h"
#include "core/planners/Planner.h"
#include "core/random/Random.h"

namespace evograsp {

struct EvoParameters {
  int chains = 16;         // M annealing chains, the population
  long steps = 5000;       // steps per chain
  long epoch_steps = 100;  // steps between selections (and snapshots)
  // At each selection the worst chains (this fraction of M, by current energy) restart from
  // copies of the best ones: the effort follows the good basins ("go with the winners").
  double selection_fraction = 0.25;
  // Selection begins once this fraction of the steps is done: until then the chains explore
  // on their own, so an early leader cannot pull every chain into its basin.
  double selection_start = 0.5;
  // When selection begins only this many of the best chains go on (0: all of them): the late,
  // cold phase refines a few basins and needs fewer chains than the exploration before it.
  int late_chains = 0;
  // The chains' schedule: GraspIt!'s Ingber temperatures with the step counter running from
  // k_start to k_end over a chain's `steps` (GraspIt!'s own run spans 30,000 to 70,000).
  double k_start = 30000;
  double k_end = 70000;
  // From `adapt_start` (a fraction of the steps) on, each chain scales its neighbour steps so
  // that about this fraction of its neighbours are legal (0: GraspIt!'s fixed steps). Chains on
  // the surface draw mostly colliding neighbours, each a full collision test; smaller steps
  // there are both cheaper and a finer local search. Adapting from the start instead shrinks
  // the steps of the exploration too, and loses basins (docs/experiments.md).
  double legal_target = 0.4;
  double adapt_start = 0.5;
  double step_shrink = 0.8;  // the scale's factor per epoch below (or, inverted, above) target
  double min_step_scale = 0.05;
  AnnealingParameters annealing;       // Ingber constants, neighbour tries, best-list settings
  long max_initial_attempts = 100000;  // uniform draws for each chain's legal start
  RandomKind random = RandomKind::LEcuyer;
  int threads = 1;  // <= 0: all hardware threads
};

void validate(const EvoParameters& parameters, const SearchSpace& space);

// The default planner: a population of GraspIt!-style annealing chains (the thesis's search
// space and SA's neighbours) under selection, one answer to the premature convergence of the
// thesis GA (chapter 5.2: hybrids with local search). Each chain anneals on a compressed
// schedule; every epoch the worst chains are replaced by copies of the best, so the population
// spreads over many basins early and concentrates its steps on the best ones late.
//
// Chain c of epoch e draws from its own stream (seed, e, c) and the chains advance in parallel,
// so results do not depend on the thread count.
class EvoPlanner final : public Planner {
 public:
  EvoPlanner(const SearchSpace& space, Objective& objective, EvoParameters parameters,
             Termination termination, double object_max_radius);

  PlanResult run(std::uint64_t seed, PlanObserver* observer = nullptr,
                 const StopToken* stop = nullptr) override;

 private:
  const SearchSpace& space_;
  Objective& objective_;
  EvoParameters parameters_;
  Termination termination_;
  double object_max_radius_;
};

}  // namespace evograsp
