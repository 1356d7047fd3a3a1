#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/model/HandModel.h"

namespace evograsp {

// Per-thread scratch of one hand: DOF and joint values and link poses. Built once from a model
// and reused; the kinematics functions below fill it without allocating.
struct HandState {
  explicit HandState(const HandModel& model);

  Eigen::VectorXd dof_values;           // DOF units (rad or mm)
  Eigen::VectorXd joint_values;         // joint values (before the DH offset)
  std::vector<Eigen::Isometry3d> X_HL;  // pose of each link in the hand frame
};

// joint_j = ratio_j × dof_{dof(j)}; does not touch the link poses.
void computeJointValues(const HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& dof_values,
                        Eigen::Ref<Eigen::VectorXd> joint_values);

// The transform of one joint at a joint value (offset added here): X_pre, then the DH motion.
Eigen::Isometry3d jointTransform(const Joint& joint, double joint_value);

// Fills state.X_HL from state.joint_values.
void forwardKinematics(const HandModel& model, HandState& state);

// Sets the DOFs (as given, no clamping), derives the joint values and runs forward kinematics.
void setDofValues(const HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& dof_values,
                  HandState& state);

}  // namespace evograsp
