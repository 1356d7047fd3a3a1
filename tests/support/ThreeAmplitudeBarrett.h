#pragma once

#include <cmath>

#include "core/model/HandModel.h"
#include "core/search/SearchSpace.h"

namespace evograsp::test {

// A made-up three-amplitude space for the Barrett (spread, the two opposed fingers together, the
// thumb), for what only spaces of more than the Barrett's own two amplitudes exercise.
inline SearchSpace threeAmplitudeBarrettSpace(const HandModel& hand) {
  EigenGraspBasis basis = hand.eigengrasps;
  basis.vectors = Eigen::MatrixXd::Zero(3, 4);
  basis.vectors(0, 0) = 1;
  basis.vectors(1, 1) = basis.vectors(1, 2) = std::sqrt(0.5);
  basis.vectors(2, 3) = 1;
  basis.amplitude_min = Eigen::Vector3d::Constant(-4);
  basis.amplitude_max = Eigen::Vector3d::Constant(4);
  basis.eigenvalues = {0.5, 0.5, 0.5};
  return SearchSpace(hand.X_HA, basis, hand.dofMin(), hand.dofMax());
}

}  // namespace evograsp::test
