#pragma once

#include <Eigen/Core>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// Closed, outward-facing triangle meshes of the primitive shapes URDF and MJCF hands use for
// collision, centred on the origin (a cylinder's axis is z). `segments` is the number of facets
// around a cylinder or sphere; the facets' vertices lie on the true surface.
TriangleMesh boxPrimitive(const Eigen::Vector3d& size);
TriangleMesh cylinderPrimitive(double radius, double length, int segments = 24);
TriangleMesh spherePrimitive(double radius, int segments = 24);
// A cylinder of `length` along z capped by hemispheres of its radius (MJCF's capsule).
TriangleMesh capsulePrimitive(double radius, double length, int segments = 24);

}  // namespace evograsp
