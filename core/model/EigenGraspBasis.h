#pragma once

#include <Eigen/Core>
#include <vector>

namespace evograsp {

// A low-dimensional posture basis: dof = origin + scale ⊙ (Eᵀ a), then clamped to the DOF
// ranges (GraspIt!'s "rigid" mapping, the one its planners use). Rows of E are unit vectors.
struct EigenGraspBasis {
  Eigen::MatrixXd vectors;        // b × D, unit rows
  Eigen::VectorXd origin;         // D
  Eigen::VectorXd scale;          // D, GraspIt!'s NORM factors (1 when absent)
  Eigen::VectorXd amplitude_min;  // b, file Limits or −4
  Eigen::VectorXd amplitude_max;  // b, file Limits or +4
  std::vector<double> eigenvalues;

  int count() const { return static_cast<int>(vectors.rows()); }
  int dimension() const { return static_cast<int>(vectors.cols()); }

  // DOF values before clamping; no allocation when `dofs` already has D entries.
  void amplitudesToDofsUnclamped(const Eigen::Ref<const Eigen::VectorXd>& amplitudes,
                                 Eigen::Ref<Eigen::VectorXd> dofs) const;
  // Least-squares amplitudes of a posture: a = (E Eᵀ)⁻¹ E ((dof − origin) ⊘ scale).
  Eigen::VectorXd dofsToAmplitudes(const Eigen::Ref<const Eigen::VectorXd>& dofs) const;

  // One unit vector per DOF, origin at mid-range: what GraspIt! uses without an eigengrasp file.
  // Unlike GraspIt!'s [-4, 4], each amplitude's range is its DOF's range about the origin.
  static EigenGraspBasis identity(const Eigen::VectorXd& dof_min, const Eigen::VectorXd& dof_max);
};

}  // namespace evograsp
