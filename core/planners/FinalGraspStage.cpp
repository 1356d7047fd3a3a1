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
                                 const FinalStageOptions& options) {
  std::vector<int> chosen;
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < best.size() && static_cast<int>(chosen.size()) < options.count;
       ++i) {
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
                            std::vector<double> state, const FinalStageOptions& options,
                            Rng& rng) {
  const AnnealingParameters A;
  const std::vector<double> J = AnnealingPlanner::jumps(space);
  Evaluation current = objective.evaluate(state.data(), worker);
  if (!current.legal) return state;
  std::vector<double> best = state, candidate(state.size());
  double best_energy = current.energy;
  for (long s = 0; s < options.refine_steps; ++s) {
    const double k = options.refine_k_start + (options.refine_k_end - options.refine_k_start) *
                                                  static_cast<double>(s) /
                                                  static_cast<double>(options.refine_steps);
    const double T_y = annealingTemperature(A.t0, A.yc, A.ydims, k) * A.neighbour_adjust;
    Evaluation ev;
    for (int attempt = 0; attempt < A.neighbour_tries && !ev.legal; ++attempt) {
      annealingNeighbour(space, J.data(), T_y, state.data(), candidate.data(), rng);
      ev = objective.evaluate(candidate.data(), worker);
    }
    if (!ev.legal) continue;
    const double T_h = annealingTemperature(A.t0, A.hc, A.hdims, k);
    if (!annealingAccepts(current.energy, ev.energy, A.error_adjust, T_h, rng)) continue;
    state.swap(candidate);
    current = ev;
    if (current.energy < best_energy) {
      best_energy = current.energy;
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
  const std::vector<int> chosen = distinctEntries(space, best, options);
  std::vector<RankedFinalGrasp> out(chosen.size());
  if (chosen.empty()) return out;
  std::vector<EvaluationScratch> scratch = makeScratch(problem, pool.size());
  std::vector<GraspWrenchSpace> wrench_spaces(static_cast<std::size_t>(pool.size()));
  FinalGraspObjective objective(problem);
  objective.prepare(pool.size());
  pool.parallelFor(
      chosen.size(),
      [&](std::size_t b, std::size_t e, int w) {
        const auto wi = static_cast<std::size_t>(w);
        Eigen::VectorXd dofs(problem.hand().dofCount());
        for (std::size_t i = b; i < e; ++i) {
          RankedFinalGrasp& g = out[i];
          g.best_index = chosen[i];
          g.state = best[static_cast<std::size_t>(chosen[i])].state;
          const auto close = [&] {
            g.pre_grasp_energy = evaluateState(problem, g.state.data(), scratch[wi]).energy;
            space.dofValues(g.state.data(), dofs);
            g.grasp = evaluateFinalGrasp(problem, space.handPose(g.state.data()), dofs,
                                         options.grasp, scratch[wi], wrench_spaces[wi]);
          };
          close();
          // Only a pre-grasp that does not close into force closure is refined.
          if (options.refine_steps > 0 && !g.grasp.quality.force_closure) {
            Rng rng = Rng::stream(seed, random, 0xF1A1, i);
            g.state = refined(space, objective, w, g.state, options, rng);
            close();
          }
        }
      },
      1);
  std::stable_sort(out.begin(), out.end(), [](const RankedFinalGrasp& a, const RankedFinalGrasp& b) {
    return a.grasp.energy < b.grasp.energy;
  });
  for (std::size_t i = 0; i < out.size(); ++i) out[i].rank = static_cast<int>(i) + 1;
  return out;
}

}  // namespace evograsp
