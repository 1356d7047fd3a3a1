#pragma once

#include <Eigen/Core>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// Closest point of a mesh to a query, in the mesh frame (mm). `triangle` indexes mesh.triangles.
struct ClosestPointResult {
  Eigen::Vector3d point;
  double distance;
  int triangle;
};

// Closest point to p on the solid triangle abc (Ericson, Real-Time Collision Detection 5.1.5).
// Degenerate and sliver triangles (zero or near-zero area, repeated corners) are handled as the
// union of their edges plus the plane projection, so the answer is always a point of the triangle.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

// Closest point to p on the segment ab (a point when a == b).
Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b);

// Exact reference: tests every triangle, the lowest index wins exact ties. Throws
// InvalidArgument on an empty mesh.
ClosestPointResult closestPointBruteForce(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace evograsp
