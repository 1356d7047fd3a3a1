#include "core/model/HandModel.h"

#include <cmath>

namespace evograsp {

Eigen::VectorXd HandModel::dofMin() const {
  Eigen::VectorXd v(dofCount());
  for (int i = 0; i < dofCount(); ++i) v[i] = dofs[static_cast<std::size_t>(i)].min;
  return v;
}

Eigen::VectorXd HandModel::dofMax() const {
  Eigen::VectorXd v(dofCount());
  for (int i = 0; i < dofCount(); ++i) v[i] = dofs[static_cast<std::size_t>(i)].max;
  return v;
}

void HandModel::clampDofs(Eigen::Ref<Eigen::VectorXd> dof_values) const {
  for (int i = 0; i < dofCount(); ++i) {
    const Dof& dof = dofs[static_cast<std::size_t>(i)];
    dof_values[i] = std::min(std::max(dof_values[i], dof.min), dof.max);
  }
}

int HandModel::findLink(int chain, int index) const {
  if (chain < 0) return index == 0 ? 0 : -1;
  if (chain >= static_cast<int>(chains.size())) return -1;
  const auto& chain_links = chains[static_cast<std::size_t>(chain)].links;
  if (index < 0 || index >= static_cast<int>(chain_links.size())) return -1;
  return chain_links[static_cast<std::size_t>(index)];
}

void intersectJointLimits(HandModel& hand) {
  for (Dof& dof : hand.dofs) {
    dof.min = -INFINITY;
    dof.max = INFINITY;
    for (const int ji : dof.joints) {
      const Joint& j = hand.joints[static_cast<std::size_t>(ji)];
      double lo = j.min / j.ratio, hi = j.max / j.ratio;
      if (j.ratio < 0) std::swap(lo, hi);
      dof.min = std::max(dof.min, lo);
      dof.max = std::min(dof.max, hi);
    }
  }
}

Eigen::Isometry3d approachFrame(const Eigen::Vector3d& reference,
                                const Eigen::Vector3d& direction) {
  const Eigen::Vector3d z = direction.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX();
  if (std::abs(z.dot(x)) > 0.9) x = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = z.cross(x).normalized();
  x = y.cross(z).normalized();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = reference;
  return X;
}

}  // namespace evograsp
