#pragma once

#include <Eigen/Geometry>

#include "core/model/HandModel.h"
#include "core/model/ObjectModel.h"

namespace evograsp {

class TriangleBins;

// How deep the hand's link surfaces (sampled 4 mm apart) lie inside the closed object mesh (mm, 0
// when none does), the hand at X_OH with `joint_values`. Exact, and independent of the simulator's
// contacts (which see only as deep as its contact patches): a vertex is inside when a ray from it
// crosses the surface an odd number of times, and its depth is its distance to the surface.
// The result is the depth of the deepest sample: a lower bound, within the sampling.
// `object_bins` are the object mesh's (they find the triangles a ray from a sample can cross).
double startPenetrationMm(const HandModel& hand, const ObjectModel& object,
                          const TriangleBins& object_bins, const Eigen::Isometry3d& X_OH,
                          const Eigen::VectorXd& joint_values);

}  // namespace evograsp
