#pragma once

#include "ui/GraspActions.h"

namespace evograsp {
struct FinalGrasp;
}

namespace evograsp::ui {

// What the UI shows of core's final grasp: where it stopped, its posture, contacts and quality.
FinalGrasp shownGrasp(const evograsp::FinalGrasp& grasp);

// GraspActions on core/grasp: the same approach, closing, contact finding and wrench space as
// `evograsp-cli quality`.
class CoreGraspActions final : public GraspActions {
 public:
  FinalGrasp autoGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                       const Eigen::VectorXd& dofs) override;
  FinalGrasp executeGrasp(const GraspProblem& problem, const std::vector<double>& state) override;
};

}  // namespace evograsp::ui
