#pragma once

#include <vector>

#include "core/grasp/FinalGrasp.h"
#include "core/planners/PlanTypes.h"
#include "core/random/Random.h"

namespace evograsp {

class ThreadPool;

struct FinalStageOptions {
  int count = 5;  // k: final grasps reported, 0 turns the stage off
  // Distinct pre-grasps carried through, best first; the k best final grasps among them are
  // reported. More candidates than k give a plan whose first pre-grasps close badly a second
  // chance at force closure, and leave out the weak ones: with 2k, a human hand's lower-ranked
  // grasps often had ε below 0.01 and slipped in physics; with 4k, none below 0.02.
  // 0 means four times k (finalCandidates).
  int candidates = 0;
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
  // While no candidate has force closure, up to this many more rounds of refine_steps each.
  int refine_rounds = 3;
  double refine_k_start = 50000;
  double refine_k_end = 70000;
  FinalGraspOptions grasp;  // the `quality` command's defaults
};

// How many pre-grasps the stage carries through: `candidates`, or 4k when that is 0.
inline int finalCandidates(const FinalStageOptions& options) {
  return options.candidates > 0 ? options.candidates : 4 * options.count;
}

// The first `candidates` distinct entries of `best` (sorted best first) in `space`, refined,
// approached, closed and scored on the pool; the `count` best by Q_final (ties keep the
// best-list order). Refinement i
// draws from its own stream of `seed`, so the result is the same at any thread count; each grasp
// is what `evograsp-cli quality` gives for its pre-grasp state.
std::vector<RankedFinalGrasp> finalGraspsOf(const GraspProblem& problem, const SearchSpace& space,
                                            const std::vector<ScoredState>& best,
                                            const FinalStageOptions& options, std::uint64_t seed,
                                            RandomKind random, ThreadPool& pool);

// The indices of the first `count` entries of `best` that are distinct from every earlier one.
std::vector<int> distinctEntries(const SearchSpace& space, const std::vector<ScoredState>& best,
                                 const FinalStageOptions& options, int count);

}  // namespace evograsp
