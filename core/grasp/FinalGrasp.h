#pragma once

#include <vector>

#include "core/evaluation/PreGraspEvaluator.h"
#include "core/grasp/ContactFinder.h"
#include "core/grasp/GraspExecution.h"
#include "core/grasp/GraspWrenchSpace.h"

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

}  // namespace evograsp
