#include "core/planners/AnnealingPlanner.h"

#include <algorithm>
#include <cmath>

#include "core/Errors.h"
#include "core/planners/PlanSupport.h"

namespace evograsp {

void validate(const AnnealingParameters& p, const SearchSpace& space) {
  const auto fail = [](const std::string& m) { throw InvalidArgument("SA: " + m); };
  if (!(p.t0 > 0) || p.ydims < 1 || p.hdims < 1 || !(p.error_adjust > 0) ||
      !(p.neighbour_adjust > 0))
    fail("schedule constants must be positive");
  if (p.k0 < 0 || p.max_steps <= p.k0)
    fail("steps must exceed the starting step K0 = " + std::to_string(p.k0) + ", got " +
         std::to_string(p.max_steps));
  if (p.neighbour_tries < 1) fail("at least one neighbour try per step is needed");
  if (p.snapshot_every < 1) fail("snapshot interval must be positive");
  requireNonZeroRanges(space, "SA");
}

std::vector<double> AnnealingPlanner::jumps(const SearchSpace& space) {
  std::vector<double> j(static_cast<std::size_t>(space.size()));
  j[SearchSpace::kTx] = 150.0;
  j[SearchSpace::kTy] = 150.0;
  j[SearchSpace::kTz] = 150.0;
  j[SearchSpace::kTheta] = M_PI / 5.0;
  j[SearchSpace::kPhi] = M_PI / 2.0;
  j[SearchSpace::kAlpha] = M_PI / 2.0;
  for (int k = SearchSpace::kFirstAmplitude; k < space.size(); ++k)
    j[static_cast<std::size_t>(k)] = 0.25 * space.range(k).width();
  return j;
}

std::vector<double> AnnealingPlanner::initialState(const SearchSpace& space) {
  std::vector<double> s(static_cast<std::size_t>(space.size()));
  const double defaults[6] = {0.0, 0.0, 350.0, 0.0, 0.0, M_PI / 2.0};
  for (int k = 0; k < space.size(); ++k) {
    const VariableRange& r = space.range(k);
    const double v = k < SearchSpace::kFirstAmplitude ? defaults[k] : r.min;
    s[static_cast<std::size_t>(k)] = std::min(std::max(v, r.min), r.max);
  }
  return s;
}

AnnealingPlanner::AnnealingPlanner(const SearchSpace& space, Objective& objective,
                                   AnnealingParameters parameters, Termination termination,
                                   double object_max_radius)
    : space_(space),
      objective_(objective),
      parameters_(parameters),
      termination_(termination),
      object_max_radius_(object_max_radius) {
  if (termination_.max_steps > 0) parameters_.max_steps = termination_.max_steps;
  validate(parameters_, space_);
}

double annealingTemperature(double t0, double c, int dims, double k) {
  return t0 * std::exp(-c * std::pow(k, 1.0 / dims));
}

double ingberStep(double T, Rng& rng) {
  const double u = rng.uniform();
  const double y = T * (std::pow(1.0 + 1.0 / T, std::abs(2.0 * u - 1.0)) - 1.0);
  return u < 0.5 ? -y : y;
}

void annealingNeighbour(const SearchSpace& space, const double* J, double T_y,
                        const double* current, double* candidate, Rng& rng) {
  for (int v = 0; v < space.size(); ++v) {
    const VariableRange& r = space.range(v);
    const double x = current[v];
    double y = x + ingberStep(T_y, rng) * J[v];
    for (int redraw = 0; y < r.min || y > r.max; ++redraw) {
      if (r.circular && redraw == 0) {
        y += y < r.min ? r.width() : -r.width();
        continue;
      }
      if (y < r.min && r.min - y < 1e-7) {
        y = r.min;
      } else if (y > r.max && y - r.max < 1e-7) {
        y = r.max;
      } else if (redraw > 10000) {
        y = std::min(std::max(y, r.min), r.max);
      } else {
        y = x + ingberStep(T_y, rng) * J[v];
      }
    }
    candidate[v] = y;
  }
}

bool annealingAccepts(double current_energy, double candidate_energy, double error_adjust,
                      double T_h, Rng& rng) {
  return candidate_energy < current_energy ||
         std::exp((current_energy - candidate_energy) * error_adjust / T_h) > rng.uniform();
}

AnnealingStep annealingStep(const SearchSpace& space, Objective& objective, int worker,
                            const AnnealingParameters& P, const double* J, double k,
                            std::vector<double>& state, double& energy,
                            std::vector<double>& candidate, Rng& rng) {
  AnnealingStep step;
  const double T_y = annealingTemperature(P.t0, P.yc, P.ydims, k) * P.neighbour_adjust;
  for (int attempt = 0; attempt < P.neighbour_tries && !step.neighbour.legal; ++attempt) {
    annealingNeighbour(space, J, T_y, state.data(), candidate.data(), rng);
    step.neighbour = objective.evaluate(candidate.data(), worker);
    if (!step.neighbour.legal) ++step.illegal;
  }
  if (!step.neighbour.legal) return step;
  const double T_h = annealingTemperature(P.t0, P.hc, P.hdims, k);
  step.accepted = annealingAccepts(energy, step.neighbour.energy, P.error_adjust, T_h, rng);
  if (step.accepted) {
    state.swap(candidate);
    energy = step.neighbour.energy;
  }
  return step;
}

PlanResult AnnealingPlanner::run(std::uint64_t seed, PlanObserver* observer,
                                 const StopToken* stop) {
  const AnnealingParameters& P = parameters_;
  const RunClock clock;
  const int dim = space_.size();
  objective_.prepare(1);
  Rng rng(seed, P.random);
  const std::vector<double> J = jumps(space_);

  PlanResult result;
  result.planner = "sa";
  result.seed = seed;
  BestList best(space_, object_max_radius_, P.best_list_size, P.best_list_distance);

  std::vector<double> current = initialState(space_);
  double current_energy = 1e8;  // GraspIt!'s: the first legal neighbour is always accepted
  // GraspIt! never checks its start; one that collides (a gripper whose closed posture
  // self-collides) can leave every neighbour illegal. Such a start is replaced by the first legal
  // uniform state of a stream of its own, so a legal start runs exactly as in GraspIt!.
  if (!objective_.evaluate(current.data(), 0).legal) {
    Rng start_rng = Rng::stream(seed, P.random, 0xA5, 0);
    long repeats = 0;
    const DrawOutcome o = drawLegalUniform(
        space_, objective_, 0, start_rng, P.max_consecutive_failures,
        [&] { return stop && stop->stopRequested(); }, current.data(), current_energy, repeats);
    result.illegal_repeats += repeats + 1;
    if (o == DrawOutcome::Impossible)
      throw InvalidArgument("SA: no legal state: the start state collides and none of " +
                            std::to_string(P.max_consecutive_failures) +
                            " uniformly random states is legal; the hand may always collide "
                            "(with itself or the object) in this search space");
    if (o == DrawOutcome::Interrupted) {
      result.stop_reason = StopReason::StopRequested;
      result.seconds = clock.elapsed();
      return result;
    }
    ++result.evaluations;
  }
  std::vector<double> candidate(current.size());
  long k = P.k0;
  long consecutive_failures = 0;
  double block_best = std::numeric_limits<double>::infinity();
  double best_so_far = std::numeric_limits<double>::infinity();
  long block_steps = 0;

  SnapshotPublisher publisher(observer, dim);
  const auto publish = [&] {
    result.curves.record(result.evaluations, block_best, best_so_far);
    block_best = std::numeric_limits<double>::infinity();
    block_steps = 0;
    if (!publisher.active()) return;
    publisher.snapshot.population = current;
    publisher.snapshot.energies = {current_energy};
    publisher.snapshot.elitists = {0};
    publisher.publish(k - P.k0, result, best_so_far, clock.elapsed(), best);
  };

  result.stop_reason = StopReason::Steps;
  while (k < P.max_steps) {
    const bool interrupted =
        (stop && stop->stopRequested()) ||
        (termination_.time_limit_s > 0 && clock.elapsed() >= termination_.time_limit_s);
    if (const auto limit =
            reachedLimit(termination_, -1, result.evaluations, best_so_far, interrupted, stop)) {
      result.stop_reason = *limit;
      break;
    }
    const double kd = static_cast<double>(k);
    const double T_y = annealingTemperature(P.t0, P.yc, P.ydims, kd) * P.neighbour_adjust;
    Evaluation ev;
    bool found = false;
    for (int attempt = 0; attempt < P.neighbour_tries && !found; ++attempt) {
      annealingNeighbour(space_, J.data(), T_y, current.data(), candidate.data(), rng);
      ev = objective_.evaluate(candidate.data(), 0);
      if (ev.legal)
        found = true;
      else
        ++result.illegal_repeats;
    }
    if (!found) {
      // GraspIt!'s FAIL: the step counter does not advance.
      if (++consecutive_failures >= P.max_consecutive_failures)
        throw InvalidArgument("SA: " + std::to_string(consecutive_failures) +
                              " iterations in a row found no legal neighbour");
      continue;
    }
    consecutive_failures = 0;
    ++result.evaluations;
    block_best = std::min(block_best, ev.energy);
    const double T_h = annealingTemperature(P.t0, P.hc, P.hdims, kd);
    const bool jump = annealingAccepts(current_energy, ev.energy, P.error_adjust, T_h, rng);
    if (jump) {
      current = candidate;
      current_energy = ev.energy;
      best.offer(current_energy, current.data());
      best_so_far = std::min(best_so_far, current_energy);
    }
    ++k;
    if (++block_steps >= P.snapshot_every) publish();
  }
  if (block_steps > 0) publish();
  result.generations = k - P.k0;
  result.best = best.entries();
  result.seconds = clock.elapsed();
  return result;
}

}  // namespace evograsp
