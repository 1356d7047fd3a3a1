#include "core/planners/RandomPlanner.h"

#include <algorithm>
#include <atomic>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"
#include "core/planners/PlanSupport.h"

namespace evograsp {

RandomPlanner::RandomPlanner(const SearchSpace& space, Objective& objective,
                             RandomSearchParameters parameters, Termination termination,
                             double object_max_radius)
    : space_(space),
      objective_(objective),
      parameters_(parameters),
      termination_(termination),
      object_max_radius_(object_max_radius) {
  if (termination_.max_evaluations > 0) parameters_.samples = termination_.max_evaluations;
  if (parameters_.samples < 1) throw InvalidArgument("random planner: samples must be positive");
  if (parameters_.batch < 1) throw InvalidArgument("random planner: batch must be positive");
  requireNonZeroRanges(space, "random planner");
}

PlanResult RandomPlanner::run(std::uint64_t seed, PlanObserver* observer, const StopToken* stop) {
  const RandomSearchParameters& P = parameters_;
  const RunClock clock;
  const int dim = space_.size();
  const auto d = static_cast<std::size_t>(dim);
  ThreadPool pool(P.threads);
  objective_.prepare(pool.size());

  PlanResult result;
  result.planner = "random";
  result.seed = seed;
  BestList best(space_, object_max_radius_, P.best_list_size, P.best_list_distance);
  const auto batch = static_cast<std::size_t>(P.batch);
  std::vector<double> states(batch * d);
  std::vector<double> energies(batch);
  std::vector<long> repeats(batch);
  std::atomic<bool> impossible{false}, aborted{false};
  double best_so_far = std::numeric_limits<double>::infinity();
  SnapshotPublisher publisher(observer, dim);

  const auto outOfTime = [&] {
    return (stop && stop->stopRequested()) ||
           (termination_.time_limit_s > 0 && clock.elapsed() >= termination_.time_limit_s);
  };
  result.stop_reason = StopReason::Evaluations;
  for (long b = 0; result.evaluations < P.samples; ++b) {
    // The sample count is the loop's own limit (it is max_evaluations when one is given).
    if (const auto limit = reachedLimit(termination_, -1, 0, best_so_far, outOfTime(), stop)) {
      result.stop_reason = *limit;
      break;
    }
    const std::size_t count =
        std::min<std::size_t>(batch, static_cast<std::size_t>(P.samples - result.evaluations));
    std::fill(repeats.begin(), repeats.end(), 0);
    pool.parallelFor(count, [&](std::size_t begin, std::size_t end, int w) {
      for (std::size_t i = begin; i < end && !aborted && !impossible; ++i) {
        Rng rng = Rng::stream(seed, P.random, static_cast<std::uint64_t>(b), i);
        const DrawOutcome o =
            drawLegalUniform(space_, objective_, w, rng, P.max_attempts_per_sample, outOfTime,
                             states.data() + i * d, energies[i], repeats[i]);
        if (o == DrawOutcome::Impossible) impossible = true;
        if (o == DrawOutcome::Interrupted) aborted = true;
      }
    });
    for (long r : repeats) result.illegal_repeats += r;
    if (impossible)
      throw InvalidArgument("random planner: no legal state in " +
                            std::to_string(P.max_attempts_per_sample) + " uniform draws");
    if (aborted) {
      result.stop_reason = interruptedReason(stop);
      break;
    }
    result.evaluations += static_cast<long>(count);
    double batch_best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) {
      best.offer(energies[i], states.data() + i * d);
      batch_best = std::min(batch_best, energies[i]);
    }
    best_so_far = std::min(best_so_far, batch_best);
    result.curves.record(result.evaluations, batch_best, best_so_far);
    result.generations = b + 1;
    if (publisher.active()) {
      PlanSnapshot& snapshot = publisher.snapshot;
      snapshot.population.assign(states.begin(), states.begin() + static_cast<long>(count * d));
      snapshot.energies.assign(energies.begin(), energies.begin() + static_cast<long>(count));
      snapshot.elitists.clear();
      publisher.publish(b + 1, result, best_so_far, clock.elapsed(), best);
    }
  }
  result.best = best.entries();
  result.seconds = clock.elapsed();
  return result;
}

}  // namespace evograsp
