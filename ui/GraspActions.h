#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/grasp/GraspContact.h"

namespace evograsp::ui {

// The seam between the UI and core/grasp (final-grasp execution).
//
// "Auto grasp", "Execute grasp", the ε/ν readout and the "final-grasp Q_final" energy are
// disabled, with the tooltip kNeedsFinalGrasp, when MainWindow is given no GraspActions: a
// viewer-only build, or tests of the UI alone. The application passes CoreGraspActions. No part
// of the UI computes or shows a final-grasp number by any other path.
inline constexpr const char* kNeedsFinalGrasp = "needs the final-grasp module";

// What a final grasp produced: the hand where it stopped, its contacts on the object and the
// grasp-wrench-space quality (ε = radius of the largest ball around the origin, ν = volume).
struct FinalGrasp {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();  // after the approach
  Eigen::VectorXd dofs;                                    // after closing
  // The closed posture: breakaway joints stop apart from their DOF, so the DOFs alone would put
  // a blocked link into the object.
  Eigen::VectorXd joint_values;
  std::vector<GraspContact> contacts;
  bool force_closure = false;
  double epsilon = 0.0;
  double volume = 0.0;
};

class GraspActions {
 public:
  virtual ~GraspActions() = default;

  // Grasp ▸ Auto grasp: close the fingers from the current placement (GraspIt!'s autoGrasp).
  virtual FinalGrasp autoGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                               const Eigen::VectorXd& dofs) = 0;
  // Planner dialog ▸ Execute grasp: approach along the approach direction from a pre-grasp
  // state (thesis chromosome), then close and measure.
  virtual FinalGrasp executeGrasp(const GraspProblem& problem,
                                  const std::vector<double>& state) = 0;
};

}  // namespace evograsp::ui
