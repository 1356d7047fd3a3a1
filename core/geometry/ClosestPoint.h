#pragma once

#include <Eigen/Core>
#include <algorithm>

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

// Closest points c1 on segment [p1, q1] and c2 on [p2, q2], the clamped parametric solution
// (Ericson, Real-Time Collision Detection 5.1.9); a segment whose squared length is at most
// `tiny` counts as a point. Returns |c1 − c2|². Inline: collision and contact loops call it
// per edge pair.
inline double closestPointsOnSegments(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                      const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                                      Eigen::Vector3d& c1, Eigen::Vector3d& c2, double tiny = 0.0) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= tiny && e <= tiny) {
    // both points
  } else if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > tiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  c1 = p1 + d1 * s;
  c2 = p2 + d2 * t;
  return (c1 - c2).squaredNorm();
}

// Exact reference: tests every triangle, the lowest index wins exact ties. Throws
// InvalidArgument on an empty mesh.
ClosestPointResult closestPointBruteForce(const TriangleMesh& mesh, const Eigen::Vector3d& p);

}  // namespace evograsp
