#include "core/planners/GeneticPlanner.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"
#include "core/planners/PlanSupport.h"

namespace evograsp {

void validate(const GeneticParameters& p, const SearchSpace& space) {
  const auto fail = [](const std::string& m) { throw InvalidArgument("GA: " + m); };
  if (p.population < 2 || p.population % 2 != 0)
    fail("population n must be an even number >= 2 (children come in pairs), got " +
         std::to_string(p.population));
  if (!(p.crossover_probability >= 0 && p.crossover_probability <= 1))
    fail("crossover probability p_c must be in [0, 1], got " +
         std::to_string(p.crossover_probability));
  if (!(p.mutation_probability >= 0 && p.mutation_probability <= 1))
    fail("mutation probability p_m must be in [0, 1], got " +
         std::to_string(p.mutation_probability));
  if (!(p.alpha >= 0) || !std::isfinite(p.alpha))
    fail("BLX alpha must be >= 0, got " + std::to_string(p.alpha));
  if (!(p.k_sigma > 0) || !std::isfinite(p.k_sigma))
    fail("K_sigma must be > 0, got " + std::to_string(p.k_sigma));
  if (p.tournament_size < 1 || (p.population + GeneticParameters::kElitists) % p.tournament_size)
    fail("tournament size must divide the population n + 2 = " +
         std::to_string(p.population + GeneticParameters::kElitists));
  if (p.max_illegal_redraws < 1 || p.max_initial_attempts < 1)
    fail("redraw limits must be positive");
  if (p.best_list_size < 1) fail("the best list needs room for at least one state");
  requireNonZeroRanges(space, "GA");
}

namespace {
struct Individual {
  double energy;
  std::vector<double> genes;
};
}  // namespace

GeneticPlanner::GeneticPlanner(const SearchSpace& space, Objective& objective,
                               GeneticParameters parameters, Termination termination,
                               double object_max_radius)
    : space_(space),
      objective_(objective),
      parameters_(parameters),
      termination_(termination),
      object_max_radius_(object_max_radius) {
  validate(parameters_, space_);
}

PlanResult GeneticPlanner::run(std::uint64_t seed, PlanObserver* observer, const StopToken* stop) {
  const GeneticParameters& P = parameters_;
  const RunClock clock;
  const int dim = space_.size();
  const auto d = static_cast<std::size_t>(dim);
  const int n = P.population;
  const int total = n + GeneticParameters::kElitists;
  ThreadPool pool(P.threads);
  objective_.prepare(pool.size());

  PlanResult result;
  result.planner = "ga";
  result.seed = seed;
  BestList best(space_, object_max_radius_, P.best_list_size, P.best_list_distance);

  std::vector<double> population(static_cast<std::size_t>(total) * d);
  std::vector<double> energies(static_cast<std::size_t>(total));
  std::vector<double> children(static_cast<std::size_t>(n) * d);
  std::vector<double> child_energies(static_cast<std::size_t>(n));
  std::vector<long> repeats(static_cast<std::size_t>(total), 0);
  // How each child of a generation came about; counted into the result once it is complete.
  enum class ChildOrigin : char { Evaluated, ParentCopy, Capped };
  std::vector<ChildOrigin> origins(static_cast<std::size_t>(n), ChildOrigin::Evaluated);
  std::atomic<bool> aborted{false};

  const auto outOfTime = [&] {
    return (stop && stop->stopRequested()) ||
           (termination_.time_limit_s > 0 && clock.elapsed() >= termination_.time_limit_s);
  };

  // Initial population: uniformly random legal individuals.
  std::atomic<bool> impossible{false};
  pool.parallelFor(
      static_cast<std::size_t>(total),
      [&](std::size_t b, std::size_t e, int w) {
        for (std::size_t i = b; i < e && !impossible && !aborted; ++i) {
          Rng rng = Rng::stream(seed, P.random, 0, i);
          const DrawOutcome o =
              drawLegalUniform(space_, objective_, w, rng, P.max_initial_attempts, outOfTime,
                               population.data() + i * d, energies[i], repeats[i]);
          if (o == DrawOutcome::Impossible) impossible = true;
          if (o == DrawOutcome::Interrupted) aborted = true;
        }
      },
      1);
  for (long r : repeats) result.illegal_repeats += r;
  if (impossible)
    throw InvalidArgument("GA: no legal state found in " + std::to_string(P.max_initial_attempts) +
                          " uniformly random states; the hand may always touch the object in "
                          "this search space");
  if (aborted) {
    result.stop_reason = interruptedReason(stop);
    result.seconds = clock.elapsed();
    return result;
  }
  result.evaluations = total;

  // The two best so far, kept as copies: they are the last two members of every population.
  std::vector<Individual> elite;
  {
    std::vector<int> order(static_cast<std::size_t>(total));
    for (int i = 0; i < total; ++i) order[static_cast<std::size_t>(i)] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return energies[static_cast<std::size_t>(a)] < energies[static_cast<std::size_t>(b)];
    });
    for (int k = 0; k < GeneticParameters::kElitists; ++k) {
      const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
      elite.push_back(
          {energies[i], std::vector<double>(population.begin() + static_cast<long>(i * d),
                                            population.begin() + static_cast<long>((i + 1) * d))});
    }
  }
  for (int i = 0; i < total; ++i)
    best.offer(energies[static_cast<std::size_t>(i)],
               population.data() + static_cast<std::size_t>(i) * d);
  result.curves.record(result.evaluations, *std::min_element(energies.begin(), energies.end()),
                       elite[0].energy);

  SnapshotPublisher publisher(observer, dim);
  const auto publish = [&](long generation) {
    if (!publisher.active()) return;
    publisher.snapshot.population = population;
    publisher.snapshot.energies = energies;
    publisher.snapshot.elitists = {n, n + 1};
    publisher.publish(generation, result, elite[0].energy, clock.elapsed(), best);
  };
  // Generation 0's population has its two best anywhere; put them last like every later one.
  for (int k = 0; k < GeneticParameters::kElitists; ++k) {
    std::copy(elite[static_cast<std::size_t>(k)].genes.begin(),
              elite[static_cast<std::size_t>(k)].genes.end(),
              population.begin() + static_cast<long>(static_cast<std::size_t>(n + k) * d));
    energies[static_cast<std::size_t>(n + k)] = elite[static_cast<std::size_t>(k)].energy;
  }
  publish(0);

  std::vector<int> mating_pool;
  Rng selection_rng(mixSeed(seed, 0xA11CE), P.random);
  long generation = 0;
  result.stop_reason = StopReason::Generations;
  for (;;) {
    // Termination is checked between generations.
    if (const auto limit = reachedLimit(termination_, generation, result.evaluations,
                                        elite[0].energy, outOfTime(), stop)) {
      result.stop_reason = *limit;
      break;
    }
    ++generation;
    tournamentSelectionWithoutReplacement(energies, P.tournament_size, selection_rng, mating_pool);
    std::fill(repeats.begin(), repeats.end(), 0);
    std::fill(origins.begin(), origins.end(), ChildOrigin::Evaluated);

    const auto pairs = static_cast<std::size_t>(n / 2);
    pool.parallelFor(
        pairs,
        [&](std::size_t b, std::size_t e, int w) {
          for (std::size_t pair = b; pair < e && !aborted; ++pair) {
            Rng rng = Rng::stream(seed, P.random, static_cast<std::uint64_t>(generation), pair);
            const double* parents[2] = {
                population.data() + static_cast<std::size_t>(mating_pool[2 * pair]) * d,
                population.data() + static_cast<std::size_t>(mating_pool[2 * pair + 1]) * d};
            const double parent_energy[2] = {
                energies[static_cast<std::size_t>(mating_pool[2 * pair])],
                energies[static_cast<std::size_t>(mating_pool[2 * pair + 1])]};
            for (std::size_t c = 0; c < 2; ++c) {
              const std::size_t slot = 2 * pair + c;
              double* child = children.data() + slot * d;
              long attempts = 0;
              for (;;) {
                const bool crossover = rng.flip(P.crossover_probability);
                for (int k = 0; k < dim; ++k) {
                  const VariableRange& r = space_.range(k);
                  double gene = parents[c][k];
                  if (crossover)
                    gene = blendCrossoverGene(parents[0][k], parents[1][k], r.min, r.max, P.alpha,
                                              P.sampling, rng);
                  if (rng.flip(P.mutation_probability))
                    gene = gaussianMutationGene(gene, r.min, r.max, P.k_sigma, P.mutation, rng);
                  child[k] = gene;
                }
                // Neither operator fired, or BLX-α of two equal parents returned the parent: the
                // child is its parent, whose (legal) energy the deterministic objective would
                // only compute again. A converged population breeds many such children.
                if (std::memcmp(child, parents[c], d * sizeof(double)) == 0) {
                  child_energies[slot] = parent_energy[c];
                  origins[slot] = ChildOrigin::ParentCopy;
                  break;
                }
                const Evaluation ev = objective_.evaluate(child, w);
                if (ev.legal) {
                  child_energies[slot] = ev.energy;
                  break;
                }
                ++repeats[slot];
                if (++attempts >= P.max_illegal_redraws) {
                  // Said in the result rather than looping on: the child is its parent again.
                  std::copy(parents[c], parents[c] + dim, child);
                  child_energies[slot] = parent_energy[c];
                  origins[slot] = ChildOrigin::Capped;
                  break;
                }
                if ((attempts & 15) == 0 && outOfTime()) {
                  aborted = true;
                  return;
                }
              }
            }
          }
        },
        1);
    for (long r : repeats) result.illegal_repeats += r;
    if (aborted) {
      // The unfinished generation is dropped; everything found before stays.
      result.stop_reason = interruptedReason(stop);
      --generation;
      break;
    }
    for (ChildOrigin o : origins) {
      result.capped_repeats += o == ChildOrigin::Capped;
      result.parent_copies += o == ChildOrigin::ParentCopy;
    }
    result.evaluations += n;

    // Survivors: the children, then the two best of {old elitists, children}.
    for (int i = 0; i < n; ++i)
      best.offer(child_energies[static_cast<std::size_t>(i)],
                 children.data() + static_cast<std::size_t>(i) * d);
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
    std::partial_sort(order.begin(), order.begin() + 2, order.end(), [&](int a, int b) {
      return child_energies[static_cast<std::size_t>(a)] <
             child_energies[static_cast<std::size_t>(b)];
    });
    const double generation_best = child_energies[static_cast<std::size_t>(order[0])];
    for (int k = 0; k < 2; ++k) {
      const auto i = static_cast<std::size_t>(order[static_cast<std::size_t>(k)]);
      const double e = child_energies[i];
      // Strictly better children displace elitists; ties keep the older individual.
      if (e < elite[0].energy) {
        elite[1] = std::move(elite[0]);
        elite[0] = {e, std::vector<double>(children.begin() + static_cast<long>(i * d),
                                           children.begin() + static_cast<long>((i + 1) * d))};
      } else if (e < elite[1].energy) {
        elite[1] = {e, std::vector<double>(children.begin() + static_cast<long>(i * d),
                                           children.begin() + static_cast<long>((i + 1) * d))};
      }
    }
    std::copy(children.begin(), children.end(), population.begin());
    std::copy(child_energies.begin(), child_energies.end(), energies.begin());
    for (int k = 0; k < GeneticParameters::kElitists; ++k) {
      std::copy(elite[static_cast<std::size_t>(k)].genes.begin(),
                elite[static_cast<std::size_t>(k)].genes.end(),
                population.begin() + static_cast<long>(static_cast<std::size_t>(n + k) * d));
      energies[static_cast<std::size_t>(n + k)] = elite[static_cast<std::size_t>(k)].energy;
    }
    result.curves.record(result.evaluations, generation_best, elite[0].energy);
    publish(generation);
  }
  result.generations = generation;
  result.best = best.entries();
  result.seconds = clock.elapsed();
  return result;
}

}  // namespace evograsp
