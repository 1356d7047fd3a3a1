#include "core/planners/PlanSupport.h"

#include "core/Errors.h"

namespace evograsp {

void requireNonZeroRanges(const SearchSpace& space, const std::string& who) {
  for (const VariableRange& r : space.ranges())
    if (!(r.max > r.min))
      throw InvalidArgument(who + ": search variable '" + r.name + "' has a zero-width range");
}

void SnapshotPublisher::publish(long generation, const PlanResult& result, double best_energy,
                                double elapsed_s, const BestList& best) {
  if (!observer_) return;
  snapshot.generation = generation;
  snapshot.evaluations = result.evaluations;
  snapshot.illegal_repeats = result.illegal_repeats;
  snapshot.elapsed_s = elapsed_s;
  snapshot.best_energy = best_energy;
  snapshot.new_points.clear();
  for (std::size_t i = published_points_; i < result.curves.size(); ++i)
    snapshot.new_points.push_back(result.curves.point(i));
  published_points_ = result.curves.size();
  snapshot.best = best.entries();
  observer_->onSnapshot(snapshot);
}

std::optional<StopReason> reachedLimit(const Termination& t, long generation, long evaluations,
                                       double best_energy, bool interrupted,
                                       const StopToken* stop) {
  if (generation >= 0 && t.max_generations > 0 && generation >= t.max_generations)
    return StopReason::Generations;
  if (t.max_evaluations > 0 && evaluations >= t.max_evaluations) return StopReason::Evaluations;
  if (best_energy <= t.target_energy) return StopReason::TargetEnergy;
  if (interrupted) return interruptedReason(stop);
  return std::nullopt;
}

DrawOutcome drawLegalUniform(const SearchSpace& space, Objective& objective, int worker, Rng& rng,
                             long max_attempts, const std::function<bool()>& interrupted,
                             double* genes, double& energy, long& repeats) {
  for (long attempt = 1;; ++attempt) {
    for (int k = 0; k < space.size(); ++k)
      genes[k] = rng.uniform(space.range(k).min, space.range(k).max);
    const Evaluation ev = objective.evaluate(genes, worker);
    if (ev.legal) {
      energy = ev.energy;
      return DrawOutcome::Legal;
    }
    ++repeats;
    if (attempt >= max_attempts) return DrawOutcome::Impossible;
    if ((attempt & 63) == 0 && interrupted()) return DrawOutcome::Interrupted;
  }
}

}  // namespace evograsp
