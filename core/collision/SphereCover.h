#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// Spheres for cheap, conservative culling ahead of the exact mesh tests: if none of a link's
// cover spheres touches an object's bounding volume, no triangle of the link can touch the
// object, so the exact test can be skipped. The converse does not hold.

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// Throws evograsp::InvalidArgument, prefixed by `context`, when the mesh has no triangles,
// a triangle indexes a missing vertex, or a vertex is not finite. Every routine of the collision
// layer calls it first, so a bad mesh is reported where it enters rather than deep in FCL.
void requireValidMesh(const TriangleMesh& mesh, const std::string& context);

// An enclosing sphere of every vertex of `mesh.vertices` (used by triangles or not): Ritter's
// pass, or the box-centred sphere when that is smaller, with the radius recomputed from the
// final centre and widened by a few ulps so that containment survives rounding. Not minimal:
// typically within 5-20 % of the optimum.
Sphere boundingSphere(const TriangleMesh& mesh);

// Spheres of radius at most max_radius_mm whose union contains every point of every triangle
// (not only the vertices: long triangles are split). Triangles are cut into similar pieces of
// radius <= 0.25 max_radius_mm; the set of pieces is cut in halves across its longest side
// until each group fits in one sphere. The count therefore grows with surface area /
// max_radius_mm^2, not with the triangle count. Deterministic.
// Throws InvalidArgument for a bad mesh, a radius that is not positive and finite, or one so
// small against the mesh that the pieces would not fit in memory (more than 4e6).
std::vector<Sphere> coverWithSpheres(const TriangleMesh& mesh, double max_radius_mm);

// Touching counts as overlapping, so the test stays conservative.
inline bool spheresOverlap(const Sphere& a, const Sphere& b) {
  const double r = a.radius + b.radius;
  return (a.center - b.center).squaredNorm() <= r * r;
}

// The sphere moved by a rigid transform (radius unchanged).
inline Sphere transformSphere(const Sphere& s, const Eigen::Isometry3d& X) {
  return Sphere{X * s.center, s.radius};
}

}  // namespace evograsp
