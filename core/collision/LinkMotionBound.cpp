#include "core/collision/LinkMotionBound.h"

#include <algorithm>
#include <cmath>

namespace evograsp {

namespace {
// Chains are short (GraspIt!'s hands have at most five joints per chain).
constexpr int kMaxChainJoints = 16;
}  // namespace

void linkMotionBounds(const HandModel& hand, const HandState& reference,
                      const std::vector<Sphere>& bounds_L,
                      const Eigen::Ref<const Eigen::VectorXd>& dof_lo,
                      const Eigen::Ref<const Eigen::VectorXd>& dof_hi, std::vector<double>& out) {
  out.assign(hand.links.size(), 0.0);
  Eigen::Isometry3d before[kMaxChainJoints];  // frame ahead of each joint, reference posture
  double reach[kMaxChainJoints];              // Δ_j of each joint
  for (const Chain& chain : hand.chains) {
    const int count = std::min(chain.joint_count, kMaxChainJoints);
    Eigen::Isometry3d X = chain.X_HB;
    for (int i = 0; i < count; ++i) {
      const int j = chain.first_joint + i;
      const Joint& joint = hand.joints[static_cast<std::size_t>(j)];
      before[i] = X * joint.X_pre;  // its z axis is the joint's axis
      X = X * jointTransform(joint, reference.joint_values[j]);
      const double q = reference.dof_values[joint.dof];
      reach[i] =
          std::abs(joint.ratio) * std::max({dof_hi[joint.dof] - q, q - dof_lo[joint.dof], 0.0});
    }
    for (int link : chain.links) {
      const auto l = static_cast<std::size_t>(link);
      const int last = hand.links[l].last_joint - chain.first_joint;
      if (last >= count) {
        out[l] = HUGE_VAL;  // a chain too long for the buffers is never proven anything
        continue;
      }
      const Eigen::Vector3d s = reference.X_HL[l] * bounds_L[l].center;
      double M = 0.0;
      for (int i = 0; i <= last; ++i) {
        if (reach[i] == 0.0) continue;
        const Joint& joint = hand.joints[static_cast<std::size_t>(chain.first_joint + i)];
        if (joint.type == JointType::Prismatic) {
          M += reach[i];
          continue;
        }
        const Eigen::Vector3d z = before[i].linear().col(2);
        const Eigen::Vector3d v = s - before[i].translation();
        const double rho = (v - z * z.dot(v)).norm();
        M += (rho + bounds_L[l].radius) * reach[i];
      }
      out[l] = M;
    }
  }
}

}  // namespace evograsp
