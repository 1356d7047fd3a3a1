#pragma once

#include <Eigen/Core>

namespace evograsp {

// A wrench (fx, fy, fz, τx, τy, τz). Declared identically in HandModel.h; the alias is repeated
// here so the grasp-quality code does not pull in the whole hand model.
using Vector6d = Eigen::Matrix<double, 6, 1>;

}  // namespace evograsp
