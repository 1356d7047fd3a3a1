#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/evaluation/PreGraspEvaluator.h"

namespace evograsp {

// States drawn uniformly over the search space's ranges (legal or not).
std::vector<double> sampleUniformStates(const SearchSpace& space, std::size_t count,
                                        std::uint64_t seed);

struct NearStateOptions {
  double start_clearance_mm = 250.0;  // start this far beyond the object's max radius
  double keep_within_mm = 20.0;       // keep a state when some link is this close to the object
  double step_mm = 2.0;               // approach step before the final bisection
  double tolerance_mm = 0.1;          // bisection stops this close to first contact
  std::size_t max_attempts_per_state = 200;
};

// Legal states touching or close to the object, as GraspIt!'s throughput reference generates
// them (graspit-results/README.md): a uniform random orientation and eigengrasp amplitudes, the
// approach axis aimed at the object origin from outside, then a move along it until the hand
// would first collide. Where a converged population lives. Throws InvalidArgument when too few
// attempts succeed (a hand that never gets near the object legally).
std::vector<double> sampleNearStates(const GraspProblem& problem, std::size_t count,
                                     std::uint64_t seed, NearStateOptions options = {});

// The hand moved along its approach direction from a state: the largest legal advance up to
// `max_advance_mm`, to within `tolerance_mm` of first contact (0 when already touching).
double approachToContact(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                         const Eigen::Ref<const Eigen::VectorXd>& dofs, double max_advance_mm,
                         double step_mm, double tolerance_mm, EvaluationScratch& scratch);

}  // namespace evograsp
