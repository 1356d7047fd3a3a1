#include "core/planners/FinalGraspStage.h"

#include <algorithm>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"
#include "core/planners/AnnealingPlanner.h"
#include "core/planners/FinalGraspObjective.h"

namespace evograsp {

namespace {

bool distinct(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
              const FinalStageOptions& options) {
  if ((a.translation() - b.translation()).norm() > options.min_distance_mm) return true;
  const Eigen::AngleAxisd turn(a.linear().transpose() * b.linear());
  return std::abs(turn.angle()) > options.min_angle_rad;
}

}  // namespace

std::vector<int> distinctEntries(const SearchSpace& space, const std::vector<ScoredState>& best,
                                 const FinalStageOptions& options, int count) {
  std::vector<int> chosen;
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < best.size() && static_cast<int>(chosen.size()) < count; ++i) {
    if (static_cast<int>(best[i].state.size()) != space.size()) continue;
    const Eigen::Isometry3d pose = space.handPose(best[i].state.data());
    if (std::all_of(poses.begin(), poses.end(),
                    [&](const Eigen::Isometry3d& p) { return distinct(p, pose, options); })) {
      chosen.push_back(static_cast<int>(i));
      poses.push_back(pose);
    }
  }
  return chosen;
}

namespace {

// A short annealing chain on the guided final energy from `state`; returns its best state.
std::vector<double> refined(const SearchSpace& space, Objective& objective, int worker,
                            std::vector<double> state, const FinalStageOptions& options, Rng& rng) {
  const AnnealingParameters A;
  const std::vector<double> J = AnnealingPlanner::jumps(space);
  const Evaluation start = objective.evaluate(state.data(), worker);
  if (!start.legal) return state;
  std::vector<double> best = state, candidate(state.size());
  double energy = start.energy, best_energy = start.energy;
  for (long s = 0; s < options.refine_steps; ++s) {
    const double k = options.refine_k_start + (options.refine_k_end - options.refine_k_start) *
                                                  static_cast<double>(s) /
                                                  static_cast<double>(options.refine_steps);
    const AnnealingStep step =
        annealingStep(space, objective, worker, A, J.data(), k, state, energy, candidate, rng);
    if (step.accepted && energy < best_energy) {
      best_energy = energy;
      best = state;
    }
  }
  return best;
}

}  // namespace

std::vector<RankedFinalGrasp> finalGraspsOf(const GraspProblem& problem, const SearchSpace& space,
                                            const std::vector<ScoredState>& best,
                                            const FinalStageOptions& options, std::uint64_t seed,
                                            RandomKind random, ThreadPool& pool) {
  if (options.count < 0) throw InvalidArgument("final grasps: the count k must not be negative");
  if (options.refine_steps < 0)
    throw InvalidArgument("final grasps: refinement steps must not be negative");
  if (options.candidates != 0 && options.candidates < options.count)
    throw InvalidArgument("final grasps: the candidates (" + std::to_string(options.candidates) +
                          ") must be at least the count k (" + std::to_string(options.count) + ")");
  const int candidates = finalCandidates(options);
  const std::vector<int> chosen = distinctEntries(space, best, options, candidates);
  std::vector<RankedFinalGrasp> out(chosen.size());
  if (chosen.empty()) return out;
  std::vector<EvaluationScratch> scratch = makeScratch(problem, pool.size());
  std::vector<GraspWrenchSpace> wrench_spaces(static_cast<std::size_t>(pool.size()));
  FinalGraspObjective objective(problem);
  objective.prepare(pool.size());
  const auto anyClosure = [&] {
    return std::any_of(out.begin(), out.end(),
                       [](const RankedFinalGrasp& g) { return g.grasp.quality.force_closure; });
  };
  // Round 0 closes every candidate and refines those without force closure; while none has
  // it, further rounds refine them on from where they are (bounded by refine_rounds).
  for (int round = 0; round <= options.refine_rounds && (round == 0 || !anyClosure()); ++round) {
    pool.parallelFor(
        chosen.size(),
        [&](std::size_t b, std::size_t e, int w) {
          const auto wi = static_cast<std::size_t>(w);
          Eigen::VectorXd dofs(problem.hand().dofCount());
          for (std::size_t i = b; i < e; ++i) {
            RankedFinalGrasp& g = out[i];
            const auto close = [&] {
              g.pre_grasp_energy = evaluateState(problem, g.state.data(), scratch[wi]).energy;
              space.dofValues(g.state.data(), dofs);
              g.grasp = evaluateFinalGrasp(problem, space.handPose(g.state.data()), dofs,
                                           options.grasp, scratch[wi], wrench_spaces[wi]);
            };
            if (round == 0) {
              g.best_index = chosen[i];
              g.state = best[static_cast<std::size_t>(chosen[i])].state;
              close();
            }
            if (options.refine_steps > 0 && !g.grasp.quality.force_closure) {
              Rng rng = Rng::stream(seed, random, 0xF1A1 + static_cast<std::uint64_t>(round), i);
              g.state = refined(space, objective, w, g.state, options, rng);
              close();
            }
          }
        },
        1);
    if (options.refine_steps == 0) break;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const RankedFinalGrasp& a, const RankedFinalGrasp& b) {
                     return a.grasp.energy < b.grasp.energy;
                   });
  if (out.size() > static_cast<std::size_t>(options.count))
    out.resize(static_cast<std::size_t>(options.count));
  for (std::size_t i = 0; i < out.size(); ++i) out[i].rank = static_cast<int>(i) + 1;
  return out;
}

}  // namespace evograsp
