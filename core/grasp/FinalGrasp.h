#pragma once

#include <vector>

#include "core/grasp/ContactFinder.h"
#include "core/grasp/GraspExecution.h"
#include "core/grasp/GraspWrenchSpace.h"
#include "core/planners/Objective.h"

namespace evograsp {

struct FinalGraspOptions {
  GraspExecutionOptions execution;
  ContactFinderOptions contacts;
  VolumeMode volume = VolumeMode::Always;
};

// A pre-grasp carried through: approach and close, the contacts, and the wrench-space quality.
struct FinalGrasp {
  ExecutedGrasp grasp;
  std::vector<GraspContact> contacts;
  GraspQuality quality;
  double energy = 0.0;  // Q_final = −(100 ε + 30 ν), thesis eq. 4.1
};

FinalGrasp evaluateFinalGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                              const Eigen::Ref<const Eigen::VectorXd>& dofs,
                              const FinalGraspOptions& options, EvaluationScratch& scratch,
                              GraspWrenchSpace& wrench_space);

// Q_final as a planner energy (thesis Tables 4.16–4.17): a state is illegal when its pre-grasp
// collides; otherwise its energy is the final grasp's −(100 ε + 30 ν). By default the hull
// volume is only computed for force-closure grasps: for the others ε = −1 and the exact energy
// 100 − 30ν differs from the 100 used here by 30ν, well under 1 for hulls of unit wrenches,
// while skipping their 6-D hull saves 1–50 ms each (an exact test proves they are not FC).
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
};

}  // namespace evograsp
