#pragma once

#include <vector>

#include "core/grasp/FinalGrasp.h"
#include "core/planners/Objective.h"

namespace evograsp {

// The planner energy of a final grasp: Q_final = −(100 ε + 30 ν) < 0 for a force-closure grasp;
// for any other, the pre-grasp's contact energy Q_pre ≥ 0 (as GraspIt!'s guided energies do) plus
// a closure gap: 50 × the distance from the origin to the hull of the closed grasp's wrenches
// (capped at 2), or 100 when nothing touches. Every force-closure grasp thus ranks before every
// other one, and a search without force closure is led towards contact and then towards grasps
// whose wrenches surround the origin, instead of seeing a flat 100.
double guidedFinalEnergy(const GraspQuality& quality, double contact_energy, double closure_gap);

// The distance from the origin to conv(wrenches) (0 when inside), by Wolfe's method; +inf for
// no wrenches.
double closureGap(const std::vector<Vector6d>& wrenches);

// Q_final as a planner energy (thesis Tables 4.16–4.17, guided as above): a state is illegal when
// its pre-grasp collides. The hull volume is computed only for force-closure grasps, the only
// ones whose energy uses it; skipping the 6-D hull of the others saves 1–50 ms each.
class FinalGraspObjective final : public Objective {
 public:
  explicit FinalGraspObjective(const GraspProblem& problem)
      : FinalGraspObjective(problem, plannerOptions()) {}
  FinalGraspObjective(const GraspProblem& problem, FinalGraspOptions options)
      : problem_(problem), options_(options) {}
  static FinalGraspOptions plannerOptions() {
    FinalGraspOptions o;
    o.volume = VolumeMode::ForceClosureOnly;
    return o;
  }
  const char* name() const override { return "final"; }
  void prepare(int workers) override;
  Evaluation evaluate(const double* state, int worker) override;

 private:
  const GraspProblem& problem_;
  FinalGraspOptions options_;
  std::vector<EvaluationScratch> scratch_;
  std::vector<GraspWrenchSpace> wrench_spaces_;
  std::vector<Eigen::VectorXd> dofs_;
  std::vector<std::vector<Vector6d>> wrenches_;
};

}  // namespace evograsp
