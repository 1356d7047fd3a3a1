#include "core/planners/EvoPlanner.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <numeric>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"
#include "core/planners/PlanSupport.h"

namespace evograsp {

void validate(const EvoParameters& p, const SearchSpace& space) {
  const auto fail = [](const std::string& m) { throw InvalidArgument("evo: " + m); };
  if (p.chains < 1) fail("at least one chain is needed, got " + std::to_string(p.chains));
  if (p.steps < 1) fail("steps per chain must be positive, got " + std::to_string(p.steps));
  if (p.epoch_steps < 1) fail("epoch steps must be positive, got " + std::to_string(p.epoch_steps));
  if (!(p.selection_fraction >= 0 && p.selection_fraction <= 0.5))
    fail("the selection fraction must be in [0, 0.5], got " + std::to_string(p.selection_fraction));
  if (p.late_chains < 0 || p.late_chains > p.chains)
    fail("late chains must be between 0 (all) and the chains (" + std::to_string(p.chains) +
         "), got " + std::to_string(p.late_chains));
  if (!(p.selection_start >= 0 && p.selection_start <= 1))
    fail("the selection start must be a fraction of the steps in [0, 1], got " +
         std::to_string(p.selection_start));
  if (!(p.k_start >= 0) || !(p.k_end > p.k_start))
    fail("the schedule needs 0 <= k_start < k_end, got " + std::to_string(p.k_start) + " and " +
         std::to_string(p.k_end));
  if (!(p.legal_target >= 0 && p.legal_target < 1))
    fail("the legal target must be a fraction in [0, 1), got " + std::to_string(p.legal_target));
  if (!(p.adapt_start >= 0 && p.adapt_start <= 1))
    fail("the adaptation start must be a fraction of the steps in [0, 1], got " +
         std::to_string(p.adapt_start));
  if (!(p.step_shrink > 0 && p.step_shrink < 1) || !(p.min_step_scale > 0 && p.min_step_scale <= 1))
    fail("the step shrink and the smallest step scale must be in (0, 1)");
  if (p.max_initial_attempts < 1) fail("the initial draw limit must be positive");
  requireNonZeroRanges(space, "evo");
  if (p.annealing.neighbour_tries < 1)
    fail("at least one neighbour try per step is needed, got " +
         std::to_string(p.annealing.neighbour_tries));
  AnnealingParameters a = p.annealing;
  a.max_steps = a.k0 + 1;  // SA's own step budget does not apply here
  validate(a, space);
}

EvoPlanner::EvoPlanner(const SearchSpace& space, Objective& objective, EvoParameters parameters,
                       Termination termination, double object_max_radius)
    : space_(space),
      objective_(objective),
      parameters_(parameters),
      termination_(termination),
      object_max_radius_(object_max_radius) {
  validate(parameters_, space_);
}

namespace {

struct AnnealingChain {
  std::vector<double> state;
  double energy = std::numeric_limits<double>::infinity();
  std::vector<double> candidate;
  long evaluations = 0;  // this epoch's
  long illegal = 0;
  double epoch_best = std::numeric_limits<double>::infinity();
  std::size_t list = 0;   // the best list this chain feeds (its index at the start)
  double step_scale = 1;  // of GraspIt!'s neighbour scale J
  std::vector<double> J;  // J × step_scale
};

// After an epoch: steps shrink while too few neighbours were legal and grow back (up to
// GraspIt!'s) while more were.
void adaptSteps(AnnealingChain& ch, const EvoParameters& P, const std::vector<double>& J) {
  if (P.legal_target <= 0) return;
  const double tried = static_cast<double>(ch.evaluations + ch.illegal);
  if (tried <= 0) return;
  const double legal = static_cast<double>(ch.evaluations) / tried;
  ch.step_scale = legal < P.legal_target ? std::max(P.min_step_scale, ch.step_scale * P.step_shrink)
                                         : std::min(1.0, ch.step_scale / P.step_shrink);
  for (std::size_t v = 0; v < J.size(); ++v) ch.J[v] = J[v] * ch.step_scale;
}

BestList mergedBest(const SearchSpace& space, double radius, const AnnealingParameters& a,
                    const std::vector<BestList>& lists) {
  BestList merged(space, radius, a.best_list_size, a.best_list_distance);
  for (const BestList& list : lists)
    for (const ScoredState& s : list.entries()) merged.offer(s.energy, s.state.data());
  return merged;
}

// Chain steps [done, done + length) of a run of `steps`: GraspIt!'s neighbours and Metropolis
// acceptance at the temperatures of the compressed schedule. An iteration whose neighbour tries
// all collide leaves the chain where it is. Returns false when `interrupted` said so.
bool advanceChain(AnnealingChain& ch, BestList& list, const SearchSpace& space,
                  Objective& objective, int worker, const EvoParameters& P, const double* J,
                  long done, long length, Rng& rng, const std::function<bool()>& interrupted) {
  const AnnealingParameters& A = P.annealing;
  ch.evaluations = ch.illegal = 0;
  ch.epoch_best = std::numeric_limits<double>::infinity();
  for (long s = 0; s < length; ++s) {
    if ((s & 15) == 15 && interrupted()) return false;
    const double k = P.k_start + (P.k_end - P.k_start) * static_cast<double>(done + s) /
                                     static_cast<double>(P.steps);
    const AnnealingStep step =
        annealingStep(space, objective, worker, A, J, k, ch.state, ch.energy, ch.candidate, rng);
    ch.illegal += step.illegal;
    if (!step.neighbour.legal) continue;  // every try collided: the chain stays where it is
    ++ch.evaluations;
    ch.epoch_best = std::min(ch.epoch_best, step.neighbour.energy);
    if (step.accepted) list.offer(ch.energy, ch.state.data());
  }
  return true;
}

// The chains' indices, best current energy first (ties by index).
void rankChains(const std::vector<AnnealingChain>& chains, std::vector<std::size_t>& order) {
  order.resize(chains.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return chains[a].energy < chains[b].energy;
  });
}

// The `replaced` worst chains continue from the states of the as many best ones.
void selectChains(std::vector<AnnealingChain>& chains, std::vector<std::size_t>& order,
                  std::size_t replaced) {
  rankChains(chains, order);
  const std::size_t M = chains.size();
  for (std::size_t i = 0; i < replaced; ++i) {
    AnnealingChain& worst = chains[order[M - 1 - i]];
    const AnnealingChain& good = chains[order[i]];
    worst.state = good.state;
    worst.energy = good.energy;
    worst.step_scale = good.step_scale;
    worst.J = good.J;
  }
}

// Only the `count` best chains go on (in their ranked order); the others' best lists stay.
void keepBestChains(std::vector<AnnealingChain>& chains, std::vector<std::size_t>& order,
                    std::size_t count) {
  rankChains(chains, order);
  std::vector<AnnealingChain> kept;
  for (std::size_t i = 0; i < count; ++i) kept.push_back(std::move(chains[order[i]]));
  chains = std::move(kept);
}

}  // namespace

PlanResult EvoPlanner::run(std::uint64_t seed, PlanObserver* observer, const StopToken* stop) {
  const EvoParameters& P = parameters_;
  const AnnealingParameters& A = P.annealing;
  const RunClock clock;
  const int dim = space_.size();
  const auto M = static_cast<std::size_t>(P.chains);
  ThreadPool pool(P.threads);
  objective_.prepare(pool.size());
  const std::vector<double> J = AnnealingPlanner::jumps(space_);

  PlanResult result;
  result.planner = "evo";
  result.seed = seed;
  std::vector<AnnealingChain> chains(M);
  std::vector<BestList> lists;
  for (std::size_t c = 0; c < M; ++c) {
    lists.emplace_back(space_, object_max_radius_, A.best_list_size, A.best_list_distance);
    chains[c].state.resize(static_cast<std::size_t>(dim));
    chains[c].candidate.resize(static_cast<std::size_t>(dim));
    chains[c].list = c;
    chains[c].J = J;
  }
  std::atomic<bool> aborted{false};
  const auto outOfTime = [&] {
    return (stop && stop->stopRequested()) ||
           (termination_.time_limit_s > 0 && clock.elapsed() >= termination_.time_limit_s);
  };
  const auto finish = [&](StopReason reason) {
    result.stop_reason = reason;
    result.best = mergedBest(space_, object_max_radius_, A, lists).entries();
    result.seconds = clock.elapsed();
    return result;
  };

  // Starts: each chain from its own uniformly random legal state.
  {
    std::atomic<bool> impossible{false};
    std::vector<long> repeats(M, 0);
    pool.parallelFor(
        M,
        [&](std::size_t b, std::size_t e, int w) {
          for (std::size_t c = b; c < e && !impossible && !aborted; ++c) {
            Rng rng = Rng::stream(seed, P.random, 0, c);
            const DrawOutcome o =
                drawLegalUniform(space_, objective_, w, rng, P.max_initial_attempts, outOfTime,
                                 chains[c].state.data(), chains[c].energy, repeats[c]);
            if (o == DrawOutcome::Impossible) impossible = true;
            if (o == DrawOutcome::Interrupted) aborted = true;
          }
        },
        1);
    for (long r : repeats) result.illegal_repeats += r;
    if (impossible)
      throw InvalidArgument("evo: no legal state found in " +
                            std::to_string(P.max_initial_attempts) +
                            " uniformly random states; the hand may always collide (with "
                            "itself or the object) in this search space");
    if (aborted) return finish(interruptedReason(stop));
    result.evaluations += static_cast<long>(M);
    for (std::size_t c = 0; c < M; ++c) lists[c].offer(chains[c].energy, chains[c].state.data());
  }

  double best_so_far = std::numeric_limits<double>::infinity();
  for (const AnnealingChain& c : chains) best_so_far = std::min(best_so_far, c.energy);
  result.curves.record(result.evaluations, best_so_far, best_so_far);

  SnapshotPublisher publisher(observer, dim);
  std::vector<std::size_t> order(M);
  const auto publish = [&](long epoch) {
    if (!publisher.active()) return;
    PlanSnapshot& s = publisher.snapshot;
    s.population.clear();
    s.energies.clear();
    for (const AnnealingChain& c : chains) {
      s.population.insert(s.population.end(), c.state.begin(), c.state.end());
      s.energies.push_back(c.energy);
    }
    rankChains(chains, order);
    s.elitists.assign(order.begin(),
                      order.begin() + static_cast<long>(std::min<std::size_t>(2, chains.size())));
    publisher.publish(epoch, result, best_so_far, clock.elapsed(),
                      mergedBest(space_, object_max_radius_, A, lists));
  };
  publish(0);

  const auto replacedOf = [&](std::size_t chain_count) {
    return static_cast<std::size_t>(P.selection_fraction * static_cast<double>(chain_count));
  };
  long done = 0;  // steps taken by every chain
  long epoch = 0;
  result.stop_reason = StopReason::Steps;
  while (done < P.steps) {
    if (const auto limit =
            reachedLimit(termination_, epoch, result.evaluations, best_so_far, outOfTime(), stop)) {
      result.stop_reason = *limit;
      break;
    }
    ++epoch;
    const long length = std::min(P.epoch_steps, P.steps - done);
    pool.parallelFor(
        chains.size(),
        [&](std::size_t b, std::size_t e, int w) {
          for (std::size_t c = b; c < e && !aborted; ++c) {
            Rng rng = Rng::stream(seed, P.random, static_cast<std::uint64_t>(epoch), c);
            if (!advanceChain(chains[c], lists[chains[c].list], space_, objective_, w, P,
                              chains[c].J.data(), done, length, rng, outOfTime))
              aborted = true;
          }
        },
        1);
    double epoch_best = std::numeric_limits<double>::infinity();
    const bool adapting = static_cast<double>(done) >= P.adapt_start * static_cast<double>(P.steps);
    for (AnnealingChain& c : chains) {
      if (adapting) adaptSteps(c, P, J);
      result.evaluations += c.evaluations;
      result.illegal_repeats += c.illegal;
      epoch_best = std::min(epoch_best, c.epoch_best);
    }
    if (aborted) {
      result.stop_reason = interruptedReason(stop);
      break;
    }
    done += length;
    for (const AnnealingChain& c : chains) best_so_far = std::min(best_so_far, c.energy);
    best_so_far = std::min(best_so_far, epoch_best);
    result.curves.record(result.evaluations, epoch_best, best_so_far);
    if (static_cast<double>(done) >= P.selection_start * static_cast<double>(P.steps)) {
      if (P.late_chains > 0 && chains.size() > static_cast<std::size_t>(P.late_chains))
        keepBestChains(chains, order, static_cast<std::size_t>(P.late_chains));
      selectChains(chains, order, replacedOf(chains.size()));
    }
    publish(epoch);
  }
  result.generations = epoch;
  return finish(result.stop_reason);
}

}  // namespace evograsp
