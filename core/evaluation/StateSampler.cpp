#include "core/evaluation/StateSampler.h"

#include <cmath>

#include "core/Errors.h"

namespace evograsp {

std::vector<double> sampleUniformStates(const SearchSpace& space, std::size_t count,
                                        std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto n = static_cast<std::size_t>(space.size());
  std::vector<double> states(count * n);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t k = 0; k < n; ++k) {
      const VariableRange& r = space.range(static_cast<int>(k));
      states[i * n + k] = r.min + u(rng) * r.width();
    }
  return states;
}

namespace {
bool legalAt(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
             const Eigen::Ref<const Eigen::VectorXd>& dofs, EvaluationScratch& scratch) {
  scratch.hand.dof_values = dofs;
  computeJointValues(problem.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
  forwardKinematics(problem.hand(), scratch.hand);
  return problem.collision().legal(X_OH, scratch.hand.X_HL, problem.distanceField(),
                                   scratch.collision);
}

Eigen::Isometry3d advanced(const GraspProblem& problem, const Eigen::Isometry3d& X_OH, double s) {
  Eigen::Isometry3d X = X_OH;
  X.translation() += X_OH.linear() * problem.hand().approachDirection() * s;
  return X;
}
}  // namespace

double approachToContact(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                         const Eigen::Ref<const Eigen::VectorXd>& dofs, double max_advance_mm,
                         double step_mm, double tolerance_mm, EvaluationScratch& scratch) {
  if (!legalAt(problem, X_OH, dofs, scratch)) return 0.0;
  // March in steps no longer than the thinnest wall we must not jump over, then bisect.
  double legal = 0.0;
  double blocked = -1.0;
  for (double s = step_mm; s <= max_advance_mm + 1e-9; s += step_mm) {
    if (!legalAt(problem, advanced(problem, X_OH, s), dofs, scratch)) {
      blocked = s;
      break;
    }
    legal = s;
  }
  if (blocked < 0) return legal;
  while (blocked - legal > tolerance_mm) {
    const double mid = 0.5 * (legal + blocked);
    (legalAt(problem, advanced(problem, X_OH, mid), dofs, scratch) ? legal : blocked) = mid;
  }
  return legal;
}

std::vector<double> sampleNearStates(const GraspProblem& problem, std::size_t count,
                                     std::uint64_t seed, NearStateOptions options) {
  const SearchSpace& space = problem.space();
  const HandModel& hand = problem.hand();
  const auto n = static_cast<std::size_t>(space.size());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  EvaluationScratch scratch(problem);
  Eigen::VectorXd amplitudes(space.amplitudeCount());
  Eigen::VectorXd dofs(hand.dofCount());
  std::vector<double> states;
  states.reserve(count * n);
  std::vector<double> state(n);
  const double start = problem.object().max_radius + options.start_clearance_mm;
  const std::size_t max_attempts = count * options.max_attempts_per_state;

  for (std::size_t attempt = 0; states.size() < count * n; ++attempt) {
    if (attempt >= max_attempts)
      throw InvalidArgument(hand.name + " on " + problem.object().name + ": only " +
                            std::to_string(states.size() / n) + " of " + std::to_string(count) +
                            " near-object states found in " + std::to_string(attempt) +
                            " attempts");
    // Uniform rotation of the approach frame (normalised Gaussian quaternion).
    const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
    for (int a = 0; a < amplitudes.size(); ++a) {
      const VariableRange& r = space.range(SearchSpace::kFirstAmplitude + a);
      amplitudes[a] = r.min + u(rng) * r.width();
    }
    std::copy(amplitudes.data(), amplitudes.data() + amplitudes.size(),
              state.begin() + SearchSpace::kFirstAmplitude);
    space.dofValues(state.data(), dofs);
    // Approach frame z aimed at the object origin from `start` away.
    Eigen::Isometry3d X_OA = Eigen::Isometry3d::Identity();
    X_OA.linear() = q.toRotationMatrix();
    X_OA.translation() = -start * X_OA.linear().col(2);
    const Eigen::Isometry3d X_OH = X_OA * hand.X_HA.inverse();
    const double s = approachToContact(problem, X_OH, dofs, 2.0 * start, options.step_mm,
                                       options.tolerance_mm, scratch);
    const Eigen::Isometry3d X_final = advanced(problem, X_OH, s);
    if (!legalAt(problem, X_final, dofs, scratch)) continue;
    bool near = false;
    for (int l = 0; l < hand.linkCount() && !near; ++l) {
      if (!problem.collision().linkCollides(l)) continue;
      near = meshDistance(problem.collision().linkMesh(l), X_final * scratch.hand.X_HL[static_cast<std::size_t>(l)],
                          problem.collision().objectMesh(), Eigen::Isometry3d::Identity()) <=
             options.keep_within_mm;
    }
    if (!near) continue;
    space.stateFromPose(X_final, dofs, state.data());
    // Keep the drawn amplitudes: the DOF projection of clamped values would lose them.
    std::copy(amplitudes.data(), amplitudes.data() + amplitudes.size(),
              state.begin() + SearchSpace::kFirstAmplitude);
    states.insert(states.end(), state.begin(), state.end());
  }
  return states;
}

}  // namespace evograsp
