#pragma once

#include <functional>
#include <optional>
#include <string>

#include "core/planners/Objective.h"
#include "core/planners/PlanTypes.h"
#include "core/random/Random.h"

namespace evograsp {

// Pieces every planner needs the same way.

// Throws InvalidArgument ("<who>: search variable 'x' has a zero-width range").
void requireNonZeroRanges(const SearchSpace& space, const std::string& who);

// Why a run ended early: the stop request when there was one, else the time limit.
inline StopReason interruptedReason(const StopToken* stop) {
  return stop && stop->stopRequested() ? StopReason::StopRequested : StopReason::TimeLimit;
}

// Hands an observer the snapshot fields every planner fills the same way: the counters, the
// curve points recorded since the previous snapshot and the best list. The caller sets the
// population, its energies and the elitists in `snapshot` first.
class SnapshotPublisher {
 public:
  SnapshotPublisher(PlanObserver* observer, int dimension) : observer_(observer) {
    snapshot.dimension = dimension;
  }
  bool active() const { return observer_ != nullptr; }
  void publish(long generation, const PlanResult& result, double best_energy, double elapsed_s,
               const BestList& best);

  PlanSnapshot snapshot;

 private:
  PlanObserver* observer_;
  std::size_t published_points_ = 0;
};

// The limit a run has reached between two of its iterations, checked in this order: the
// generations (when `generation` >= 0), the evaluations, the target energy, then the stop request
// or the time limit (`interrupted`). Nothing when the run goes on.
std::optional<StopReason> reachedLimit(const Termination& termination, long generation,
                                       long evaluations, double best_energy, bool interrupted,
                                       const StopToken* stop);

enum class DrawOutcome { Legal, Impossible, Interrupted };

// Draws uniform states into `genes` until one is legal (its energy goes to `energy`), counting
// the illegal ones in `repeats`; gives up after `max_attempts` draws or when `interrupted`
// (polled every 64 draws) says so.
DrawOutcome drawLegalUniform(const SearchSpace& space, Objective& objective, int worker, Rng& rng,
                             long max_attempts, const std::function<bool()>& interrupted,
                             double* genes, double& energy, long& repeats);

}  // namespace evograsp
