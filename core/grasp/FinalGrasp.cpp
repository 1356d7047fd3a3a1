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

void FinalGraspObjective::prepare(int workers) {
  if (static_cast<int>(scratch_.size()) >= workers) return;
  scratch_ = makeScratch(problem_, workers);
  wrench_spaces_.clear();
  dofs_.clear();
  for (int w = 0; w < workers; ++w) {
    wrench_spaces_.emplace_back();
    dofs_.emplace_back(problem_.hand().dofCount());
  }
}

Evaluation FinalGraspObjective::evaluate(const double* state, int worker) {
  const auto w = static_cast<std::size_t>(worker);
  const SearchSpace& space = problem_.space();
  const Eigen::Isometry3d X_OH = space.handPose(state);
  space.dofValues(state, dofs_[w]);
  EvaluationScratch& s = scratch_[w];
  s.hand.dof_values = dofs_[w];
  computeJointValues(problem_.hand(), s.hand.dof_values, s.hand.joint_values);
  forwardKinematics(problem_.hand(), s.hand);
  if (!problem_.collision().legal(X_OH, s.hand.X_HL, problem_.distanceField(), s.collision))
    return {false, std::numeric_limits<double>::infinity()};
  const FinalGrasp f = evaluateFinalGrasp(problem_, X_OH, dofs_[w], options_, s, wrench_spaces_[w]);
  return {true, f.energy};
}

}  // namespace evograsp
