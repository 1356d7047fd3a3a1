#include "core/evaluation/PreGraspEvaluator.h"

#include <limits>

#include "core/Errors.h"
#include "core/energy/ContactEnergy.h"
#include "core/parallel/ThreadPool.h"

namespace evograsp {

EvaluationScratch::EvaluationScratch(const GraspProblem& problem)
    : hand(problem.hand()),
      dofs(problem.hand().dofCount()),
      self_cells(problem.hand()),
      live_contacts(problem.hand().linkCount()) {}

double preGraspEnergy(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                      EvaluationScratch& scratch) {
  if (problem.contactMode() == ContactMode::Live)
    return liveContactEnergy(problem.collision(), X_OH, scratch.hand.X_HL, scratch.live_contacts);
  return contactEnergy(problem.hand().virtual_contacts, X_OH, scratch.hand.X_HL,
                       problem.distanceField());
}

namespace {
// `amplitudes` is null for postures that do not come from the space's amplitudes.
Evaluation evaluatePlaced(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                          const double* amplitudes, EvaluationScratch& scratch) {
  forwardKinematics(problem.hand(), scratch.hand);
  const HandCollisionModel& collision = problem.collision();
  Evaluation e;
  e.legal =
      collision.clearOfObject(X_OH, scratch.hand.X_HL, problem.distanceField(), scratch.collision);
  if (e.legal) {
    // Looked up only now: most illegal states touch the object, and their cells need no filling.
    const SelfCollisionCells* cells = problem.selfCollisionCells();
    const std::uint64_t skip =
        cells && amplitudes ? cells->clearPairs(amplitudes, scratch.self_cells) : 0;
    e.legal = collision.clearOfSelf(scratch.hand.X_HL, scratch.collision, skip);
  }
  e.energy =
      e.legal ? preGraspEnergy(problem, X_OH, scratch) : std::numeric_limits<double>::infinity();
  return e;
}
}  // namespace

Evaluation evaluateState(const GraspProblem& problem, const double* state,
                         EvaluationScratch& scratch) {
  const SearchSpace& space = problem.space();
  const Eigen::Isometry3d X_OH = space.handPose(state);
  space.dofValues(state, scratch.hand.dof_values);
  computeJointValues(problem.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
  return evaluatePlaced(problem, X_OH, state + SearchSpace::kFirstAmplitude, scratch);
}

Evaluation evaluatePose(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                        const Eigen::Ref<const Eigen::VectorXd>& dofs, EvaluationScratch& scratch) {
  if (dofs.size() != problem.hand().dofCount())
    throw InvalidArgument("expected " + std::to_string(problem.hand().dofCount()) +
                          " DOF values, got " + std::to_string(dofs.size()));
  scratch.hand.dof_values = dofs;
  computeJointValues(problem.hand(), scratch.hand.dof_values, scratch.hand.joint_values);
  return evaluatePlaced(problem, X_OH, nullptr, scratch);
}

Evaluation evaluateJoints(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                          const Eigen::Ref<const Eigen::VectorXd>& dofs,
                          const Eigen::Ref<const Eigen::VectorXd>& joint_values,
                          EvaluationScratch& scratch) {
  const HandModel& hand = problem.hand();
  if (dofs.size() != hand.dofCount() ||
      joint_values.size() != static_cast<Eigen::Index>(hand.joints.size()))
    throw InvalidArgument("expected " + std::to_string(hand.dofCount()) + " DOF values and " +
                          std::to_string(hand.joints.size()) + " joint values, got " +
                          std::to_string(dofs.size()) + " and " +
                          std::to_string(joint_values.size()));
  scratch.hand.dof_values = dofs;
  scratch.hand.joint_values = joint_values;
  return evaluatePlaced(problem, X_OH, nullptr, scratch);
}

void evaluateBatch(const GraspProblem& problem, const double* states, std::size_t count,
                   Evaluation* results, ThreadPool& pool, std::vector<EvaluationScratch>& scratch) {
  if (scratch.size() < static_cast<std::size_t>(pool.size()))
    throw InvalidArgument("evaluateBatch needs one scratch per pool worker");
  const auto stride = static_cast<std::size_t>(problem.space().size());
  pool.parallelFor(count, [&](std::size_t begin, std::size_t end, int worker) {
    EvaluationScratch& s = scratch[static_cast<std::size_t>(worker)];
    for (std::size_t i = begin; i < end; ++i)
      results[i] = evaluateState(problem, states + i * stride, s);
  });
}

std::vector<EvaluationScratch> makeScratch(const GraspProblem& problem, int count) {
  std::vector<EvaluationScratch> scratch;
  scratch.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) scratch.emplace_back(problem);
  return scratch;
}

}  // namespace evograsp
