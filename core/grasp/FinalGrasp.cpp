#include "core/grasp/FinalGrasp.h"

namespace evograsp {

FinalGrasp evaluateFinalGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                              const Eigen::Ref<const Eigen::VectorXd>& dofs,
                              const FinalGraspOptions& options, EvaluationScratch& scratch,
                              GraspWrenchSpace& wrench_space) {
  FinalGrasp f;
  f.grasp = executeGrasp(problem, X_OH, dofs, options.execution, scratch);
  if (!f.grasp.pre_grasp_collides) {
    f.contacts = findContacts(problem, f.grasp.X_OH, f.grasp.X_HL, options.contacts);
    f.quality = wrench_space.evaluate(f.contacts, problem.object().cog, problem.object().max_radius,
                                      options.volume);
  } else {
    f.quality.note = f.grasp.note;
  }
  f.energy = finalGraspEnergy(f.quality);
  return f;
}

}  // namespace evograsp
