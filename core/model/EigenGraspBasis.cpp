#include "core/model/EigenGraspBasis.h"

#include <Eigen/Cholesky>

namespace evograsp {

void EigenGraspBasis::amplitudesToDofsUnclamped(const Eigen::Ref<const Eigen::VectorXd>& amplitudes,
                                                Eigen::Ref<Eigen::VectorXd> dofs) const {
  dofs.noalias() = vectors.transpose() * amplitudes;
  dofs = origin + scale.cwiseProduct(dofs);
}

Eigen::VectorXd EigenGraspBasis::dofsToAmplitudes(const Eigen::Ref<const Eigen::VectorXd>& dofs) const {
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
  basis.amplitude_min = Eigen::VectorXd::Constant(n, -4.0);
  basis.amplitude_max = Eigen::VectorXd::Constant(n, 4.0);
  basis.eigenvalues.assign(static_cast<std::size_t>(n), 0.5);
  return basis;
}

}  // namespace evograsp
