#pragma once

#include <cstdint>

#include "core/planners/Objective.h"
#include "core/planners/PlanTypes.h"
#include "core/planners/Planner.h"
#include "core/random/Random.h"

namespace evograsp {

struct RandomSearchParameters {
  long samples = 500000;  // legal states evaluated (the GA's 5,000 × 100)
  int batch = 100;        // one curve point and snapshot per batch
  long max_attempts_per_sample = 100000;
  std::size_t best_list_size = 20;
  double best_list_distance = 0.2;
  RandomKind random = RandomKind::LEcuyer;
  int threads = 1;
};

// The thesis's baseline: uniformly random legal states. Sample i of batch b draws from its own
// stream, so results do not depend on the thread count.
class RandomPlanner final : public Planner {
 public:
  RandomPlanner(const SearchSpace& space, Objective& objective, RandomSearchParameters parameters,
                Termination termination, double object_max_radius);
  PlanResult run(std::uint64_t seed, PlanObserver* observer = nullptr,
                 const StopToken* stop = nullptr) override;

 private:
  const SearchSpace& space_;
  Objective& objective_;
  RandomSearchParameters parameters_;
  Termination termination_;
  double object_max_radius_;
};

}  // namespace evograsp
