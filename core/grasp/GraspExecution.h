#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/evaluation/PreGraspEvaluator.h"

namespace evograsp {

struct GraspExecutionOptions {
  bool approach = true;
  double approach_distance_mm = 50.0;  // thesis §4.5: at most 50 mm along the approach direction
  bool close = true;
  double speed_factor = 1.0;         // GraspIt!'s autoGrasp: a DOF steps 0.01·velocity·speed rad
  int max_iterations = 500;          // GraspIt!'s failsafe, in those steps
  double gap_mm = 0.1;               // moves end with the closest pair 0–0.1 mm apart
  double exact_step_mm = 1.0;        // largest unchecked motion near the surface: no tunnelling
  double max_step_iterations = 5.0;  // self-collision has no distance bound: keep steps small
};

// The final grasp made from a pre-grasp: the hand pose after the approach, the posture after
// closing (joint values, since breakaway joints freeze apart from their DOF), and what touches.
struct ExecutedGrasp {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs;
  Eigen::VectorXd joint_values;
  std::vector<Eigen::Isometry3d> X_HL;
  bool pre_grasp_collides = false;  // nothing was moved
  bool approach_made_contact = false;
  double approach_mm = 0.0;
  double close_iterations = 0.0;  // in GraspIt! autoGrasp steps
  // Work done while closing, for benchmarks: motion steps taken, and configurations checked
  // for collision (the steps' ends plus the bisection's probes).
  int close_steps = 0;
  int close_checks = 0;
  std::vector<int> stopped_links;  // links stopped by contact while closing
  std::string note;
};

// GraspIt!'s autoGrasp after the thesis's approach: move the hand along its approach
// direction up to `approach_distance_mm` until the first contact (back to the start if none),
// then close every DOF towards the limit its default velocity points to, all at once. A link
// that touches stops its chain's joints up to it; a breakaway DOF (Barrett) keeps driving the
// distal joint after the proximal one stops. Motion advances by certified safe steps (distance
// bounds), then exact collision checks and bisection near contact, so thin walls are never
// crossed. Self-collisions between links stop them too.
ExecutedGrasp executeGrasp(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                           const Eigen::Ref<const Eigen::VectorXd>& dofs,
                           const GraspExecutionOptions& options, EvaluationScratch& scratch);

}  // namespace evograsp
