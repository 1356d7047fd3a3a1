#pragma once

#include <Eigen/Geometry>

#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"

namespace evograsp {

// How deep the hand's link surfaces (sampled 4 mm apart) lie inside the closed object mesh (mm, 0
// when none does), the hand at X_OH with `joint_values`. Exact, and independent of the simulator's
// contacts (which see only as deep as its contact patches): a vertex is inside when a ray from it
// crosses the surface an odd number of times, and its depth is its distance to the surface.
// The result is the depth of the deepest sample: a lower bound, within the sampling.
double startPenetrationMm(const HandModel& hand, const ObjectModel& object,
                          const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& joint_values);

}  // namespace evograsp
