#pragma once

#include <vector>

#include "core/grasp/FinalGrasp.h"
#include "core/planners/PlanTypes.h"
#include "core/random/Random.h"

namespace evograsp {

class ThreadPool;

struct FinalStageOptions {
  int count = 5;  // k: pre-grasps carried through, 0 turns the stage off
  // Two pre-grasps are distinct when their hand poses are farther apart than this in position
  // or in angle; of close ones only the better (earlier in the best list) is carried through.
  double min_distance_mm = 10.0;
  double min_angle_rad = 10.0 * M_PI / 180.0;
  // Each chosen pre-grasp that does not close into force closure is refined by a short
  // annealing chain on the guided final-grasp energy (FinalGraspObjective) before it is
  // reported: the pre-grasps that minimise Q_pre often close into grasps without force closure
  // (a Barrett's fingers side by side on one face), and a few nearby steps find one that closes
  // around the object. 0 steps reports the pre-grasps as they
  // are. The schedule is GraspIt!'s late one, k_start to k_end.
  long refine_steps = 60;
  double refine_k_start = 50000;
  double refine_k_end = 70000;
  FinalGraspOptions grasp;  // the `quality` command's defaults
};

// The first `count` distinct entries of `best` (sorted best first) in `space`, refined, approached,
// closed and scored on the pool, ranked by Q_final (ties keep the best-list order). Refinement i
// draws from its own stream of `seed`, so the result is the same at any thread count; each grasp
// is what `evograsp-cli quality` gives for its pre-grasp state.
std::vector<RankedFinalGrasp> finalGraspsOf(const GraspProblem& problem, const SearchSpace& space,
                                            const std::vector<ScoredState>& best,
                                            const FinalStageOptions& options, std::uint64_t seed,
                                            RandomKind random, ThreadPool& pool);

// The indices into `best` that the stage would carry through.
std::vector<int> distinctEntries(const SearchSpace& space, const std::vector<ScoredState>& best,
                                 const FinalStageOptions& options);

}  // namespace evograsp
