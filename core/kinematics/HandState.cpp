#include "core/kinematics/HandState.h"

#include <cassert>
#include <cmath>

namespace evograsp {

HandState::HandState(const HandModel& model)
    : dof_values(Eigen::VectorXd::Zero(model.dofCount())),
      joint_values(Eigen::VectorXd::Zero(model.jointCount())),
      X_HL(static_cast<std::size_t>(model.linkCount()), Eigen::Isometry3d::Identity()) {}

void computeJointValues(const HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& dof_values,
                        Eigen::Ref<Eigen::VectorXd> joint_values) {
  assert(dof_values.size() == model.dofCount());
  assert(joint_values.size() == model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) {
    const Joint& joint = model.joints[static_cast<std::size_t>(j)];
    joint_values[j] = joint.ratio * dof_values[joint.dof];
  }
}

Eigen::Isometry3d jointTransform(const Joint& joint, double joint_value) {
  const bool revolute = joint.type == JointType::Revolute;
  const double theta = revolute ? joint_value + joint.offset : joint.theta;
  const double d = revolute ? joint.d : joint_value + joint.offset;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(joint.alpha), sa = std::sin(joint.alpha);
  // Rz(θ)·Tz(d)·Tx(a)·Rx(α) written out.
  Eigen::Isometry3d A;
  A.matrix() << ct, -st * ca, st * sa, joint.a * ct,  //
      st, ct * ca, -ct * sa, joint.a * st,            //
      0, sa, ca, d,                                   //
      0, 0, 0, 1;
  return joint.X_pre * A;
}

void forwardKinematics(const HandModel& model, HandState& state) {
  assert(state.X_HL.size() == model.links.size());
  state.X_HL[0].setIdentity();
  for (const Chain& chain : model.chains) {
    // Links of a chain come in joint order, so one sweep along the joints serves them all.
    Eigen::Isometry3d X_HF = chain.X_HB;
    int joint = chain.first_joint - 1;
    for (int link_index : chain.links) {
      Link const& link = model.links[static_cast<std::size_t>(link_index)];
      while (joint < link.last_joint) {
        ++joint;
        X_HF = X_HF * jointTransform(model.joints[static_cast<std::size_t>(joint)],
                                     state.joint_values[joint]);
      }
      state.X_HL[static_cast<std::size_t>(link_index)] = X_HF;
    }
  }
}

void setDofValues(const HandModel& model, const Eigen::Ref<const Eigen::VectorXd>& dof_values,
                  HandState& state) {
  state.dof_values = dof_values;
  computeJointValues(model, state.dof_values, state.joint_values);
  forwardKinematics(model, state);
}

}  // namespace evograsp
