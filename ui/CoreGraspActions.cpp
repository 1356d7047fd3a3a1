#include "ui/CoreGraspActions.h"

#include "core/grasp/FinalGrasp.h"

namespace evograsp::ui {

FinalGrasp shownGrasp(const evograsp::FinalGrasp& f) {
  FinalGrasp g;
  g.X_OH = f.grasp.X_OH;
  g.dofs = f.grasp.dofs;
  g.joint_values = f.grasp.joint_values;
  g.contacts = f.contacts;
  g.force_closure = f.quality.force_closure;
  g.epsilon = f.quality.epsilon;
  g.volume = f.quality.volume;
  return g;
}

namespace {
FinalGrasp run(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
               const Eigen::VectorXd& dofs, bool approach) {
  FinalGraspOptions options;
  options.execution.approach = approach;
  EvaluationScratch scratch(problem);
  GraspWrenchSpace wrench_space;
  return shownGrasp(evaluateFinalGrasp(problem, X_OH, dofs, options, scratch, wrench_space));
}
}  // namespace

FinalGrasp CoreGraspActions::autoGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                                       const Eigen::VectorXd& dofs) {
  return run(problem, X_OH, dofs, false);  // GraspIt!'s Auto grasp closes in place
}

FinalGrasp CoreGraspActions::executeGrasp(const GraspProblem& problem,
                                          const std::vector<double>& state) {
  const SearchSpace& space = problem.space();
  Eigen::VectorXd dofs(problem.hand().dofCount());
  space.dofValues(state.data(), dofs);
  return run(problem, space.handPose(state.data()), dofs, true);
}

}  // namespace evograsp::ui
