#include "core/model/EigenGraspBasis.h"

#include <Eigen/Cholesky>

namespace evograsp {

void EigenGraspBasis::amplitudesToDofsUnclamped(const Eigen::Ref<const Eigen::VectorXd>& amplitudes,
                                                Eigen::Ref<Eigen::VectorXd> dofs) const {
  dofs.noalias() = vectors.transpose() * amplitudes;
  dofs = origin + scale.cwiseProduct(dofs);
}

Eigen::VectorXd EigenGraspBasis::dofsToAmplitudes(
    const Eigen::Ref<const Eigen::VectorXd>& dofs) const {
  const Eigen::VectorXd centred = (dofs - origin).cwiseQuotient(scale);
  const Eigen::MatrixXd gram = vectors * vectors.transpose();
  return gram.ldlt().solve(vectors * centred);
}

EigenGraspBasis EigenGraspBasis::identity(const Eigen::VectorXd& dof_min,
                                          const Eigen::VectorXd& dof_max) {
  EigenGraspBasis basis;
  const auto n = dof_min.size();
  basis.vectors = Eigen::MatrixXd::Identity(n, n);
  basis.origin = 0.5 * (dof_min + dof_max);
  basis.scale = Eigen::VectorXd::Ones(n);
  // Each amplitude spans its DOF's range exactly. GraspIt!'s fixed [-4, 4] clamps most of that
  // range for a DOF of half a radian, and a planner then starts in the clamped posture.
  basis.amplitude_min = dof_min - basis.origin;
  basis.amplitude_max = dof_max - basis.origin;
  basis.eigenvalues.assign(static_cast<std::size_t>(n), 0.5);
  return basis;
}

}  // namespace evograsp
