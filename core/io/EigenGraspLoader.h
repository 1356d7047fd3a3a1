#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/EigenGraspBasis.h"

namespace evograsp::io {

// Reads a GraspIt! eigengrasp file (<EigenGrasps dimensions="D">). D must equal the hand's DOF
// count. EG vectors are normalised to unit length and the origin clamped into the DOF ranges,
// as GraspIt! does; each correction is appended to `warnings`. Throws LoadError.
EigenGraspBasis loadEigenGrasps(const std::filesystem::path& file, const Eigen::VectorXd& dof_min,
                                const Eigen::VectorXd& dof_max, std::vector<std::string>& warnings);

}  // namespace evograsp::io
