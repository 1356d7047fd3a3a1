#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/planners/AnnealingPlanner.h"
#include "core/planners/EvoPlanner.h"
#include "core/planners/FinalGraspStage.h"
#include "core/planners/GeneticPlanner.h"
#include "core/planners/RandomPlanner.h"

namespace evograsp {

// One plan, as the CLI, the GUI, `compare` and the tests ask for it: the planner and energy by
// name, every planner's parameters (only the chosen one's are used), when to stop, the seed and
// the threads. The settings shared by all planners (threads, random generator, best-list size)
// are given once here and override the per-planner copies.
struct PlanRequest {
  std::string planner = "evo";     // evo, ga, sa or random (plannerNames())
  std::string energy = "contact";  // contact (Q_pre) or final (Q_final, guided)
  GeneticParameters genetic;
  AnnealingParameters annealing;
  RandomSearchParameters random_search;
  EvoParameters evo;
  // Zero limits leave each planner its own budget: 5,000 GA generations, SA's 70,000 steps,
  // 500,000 random samples, evo's steps per chain.
  Termination termination;
  std::uint64_t seed = 1;
  int threads = 1;  // <= 0: all hardware threads
  RandomKind random = RandomKind::LEcuyer;
  std::size_t best_list_size = 20;
  FinalStageOptions final_stage;  // carried out after the search; count 0 skips it
};

// The planner names, the default first.
const std::vector<std::string>& plannerNames();
const std::vector<std::string>& energyNames();

// The request with every default filled in, as the planner will run it: shared settings copied
// into the chosen planner's parameters and the default budget set. Throws InvalidArgument
// naming an unknown planner or energy, or an impossible parameter.
PlanRequest resolved(const PlanRequest& request, const SearchSpace& space);

}  // namespace evograsp
