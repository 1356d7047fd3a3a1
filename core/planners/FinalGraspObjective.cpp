#include "core/planners/FinalGraspObjective.h"

#include <algorithm>
#include <cmath>

#include "core/grasp/MinNormPoint.h"

namespace evograsp {

double guidedFinalEnergy(const GraspQuality& quality, double contact_energy, double closure_gap) {
  if (quality.force_closure) return finalGraspEnergy(quality);
  constexpr double kGapWeight = 50.0, kMaxGap = 2.0;
  const double gap = std::isfinite(closure_gap) ? std::min(closure_gap, kMaxGap) : kMaxGap;
  return contact_energy + kGapWeight * gap;
}

double closureGap(const std::vector<Vector6d>& wrenches) {
  if (wrenches.empty()) return std::numeric_limits<double>::infinity();
  const MinNormResult<6> r = minNormPoint<6>(wrenches);
  if (r.status == MinNormStatus::OriginInside) return 0.0;
  return r.distance;
}

void FinalGraspObjective::prepare(int workers) {
  if (static_cast<int>(scratch_.size()) >= workers) return;
  scratch_ = makeScratch(problem_, workers);
  wrench_spaces_.clear();
  dofs_.clear();
  for (int w = 0; w < workers; ++w) {
    wrench_spaces_.emplace_back();
    dofs_.emplace_back(problem_.hand().dofCount());
  }
  wrenches_.resize(static_cast<std::size_t>(workers));
}

Evaluation FinalGraspObjective::evaluate(const double* state, int worker) {
  const auto w = static_cast<std::size_t>(worker);
  EvaluationScratch& s = scratch_[w];
  const Evaluation pre = evaluateState(problem_, state, s);
  if (!pre.legal) return pre;
  const SearchSpace& space = problem_.space();
  space.dofValues(state, dofs_[w]);
  const FinalGrasp f =
      evaluateFinalGrasp(problem_, space.handPose(state), dofs_[w], options_, s, wrench_spaces_[w]);
  double gap = 0.0;
  if (!f.quality.force_closure) {
    std::vector<Vector6d>& w_buffer = wrenches_[w];
    w_buffer.clear();
    for (const GraspContact& c : f.contacts)
      contactWrenches(c, problem_.object().cog, problem_.object().max_radius, w_buffer);
    gap = closureGap(w_buffer);
  }
  return {true, guidedFinalEnergy(f.quality, pre.energy, gap)};
}

}  // namespace evograsp
