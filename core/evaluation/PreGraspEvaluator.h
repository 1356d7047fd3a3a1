#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/collision/HandCollisionModel.h"
#include "core/energy/LiveContactEnergy.h"
#include "core/evaluation/GraspProblem.h"
#include "core/kinematics/HandState.h"

namespace evograsp {

class ThreadPool;

// The result of one evaluation. Illegal states get no energy (GraspIt! sets it to 0 and never
// compares it); `energy` is +inf for them so that no planner can mistake one for a good state.
struct Evaluation {
  bool legal = false;
  double energy = 0.0;
};

// One thread's working memory for evaluations: joint values, link poses, FCL traversal stack,
// the live contacts' closest pairs.
// Create one per thread from the problem and reuse it; evaluating allocates nothing.
struct EvaluationScratch {
  explicit EvaluationScratch(const GraspProblem& problem);

  HandState hand;
  Eigen::VectorXd dofs;
  HandCollisionScratch collision;
  SelfCollisionCellsScratch self_cells;
  LiveContactScratch live_contacts;
};

// Q_pre of the hand placed at X_OH with the link poses in scratch.hand.X_HL, in the problem's
// contact mode (legality not checked).
double preGraspEnergy(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                      EvaluationScratch& scratch);

// State (thesis chromosome) → hand pose and DOFs → legality → Q_pre. Self pairs that the
// problem's self-collision cells prove apart for the state's amplitudes are not tested.
Evaluation evaluateState(const GraspProblem& problem, const double* state,
                         EvaluationScratch& scratch);

// The same from a hand pose in the object frame and DOF values (used as given). Every self pair
// is tested: the DOFs need not come from amplitudes.
Evaluation evaluatePose(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                        const Eigen::Ref<const Eigen::VectorXd>& dofs, EvaluationScratch& scratch);

// The same at given joint values: a closed grasp's posture, where breakaway joints froze apart
// from their DOF (GraspExecution), so that the DOFs alone would put links into the object.
// `dofs` is kept in the scratch for the record only.
Evaluation evaluateJoints(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                          const Eigen::Ref<const Eigen::VectorXd>& dofs,
                          const Eigen::Ref<const Eigen::VectorXd>& joint_values,
                          EvaluationScratch& scratch);

// Evaluates `count` states stored row after row (space().size() values each) on the pool.
// `scratch` holds one entry per pool worker. Each result depends only on its state, so the
// output is bit-identical to evaluating the states one by one.
void evaluateBatch(const GraspProblem& problem, const double* states, std::size_t count,
                   Evaluation* results, ThreadPool& pool, std::vector<EvaluationScratch>& scratch);

std::vector<EvaluationScratch> makeScratch(const GraspProblem& problem, int count);

}  // namespace evograsp
