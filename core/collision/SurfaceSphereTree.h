#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/geometry/MeshDistanceField.h"
#include "core/geometry/TriangleBins.h"
#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// Per-thread buffers of SurfaceSphereTree queries; reused so queries do not allocate.
struct SphereTreeScratch {
  // Per object triangle, the query epoch in which it was last tested: a triangle listed in
  // several cells is tested once per link triangle.
  std::vector<std::uint32_t> tested;
  std::uint32_t epoch = 0;
};

// A binary tree of bounding spheres over one mesh's triangles, for the exact link-versus-object
// test against an object's distance field. A subtree is skipped when the field proves the
// object surface is farther than the subtree's sphere; at the leaves each remaining triangle is
// tested exactly against the object triangles within its reach. The answer is the brute-force
// one — "does some triangle pair intersect (touching counts)" — which is FCL's collide answer,
// but near contact it costs a few descents instead of a walk along the whole contact region.
class SurfaceSphereTree {
 public:
  // Triangles longer than `max_edge_mm` are split (for the tree only; the surface is the same)
  // so that a leaf near the object reaches only a handful of object triangles.
  explicit SurfaceSphereTree(const TriangleMesh& mesh, double max_edge_mm = 4.0);

  // True when a triangle of this mesh, posed by X_OM in the field's frame, intersects or touches
  // a triangle of the field's mesh.
  // `bins` holds the same object mesh as `field`.
  bool touches(const Eigen::Isometry3d& X_OM, const MeshDistanceField& field,
               const TriangleBins& bins, SphereTreeScratch& scratch) const;

  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t leafTriangleCount() const { return corners_.size() / 3; }

 private:
  struct Node {
    Eigen::Vector3d center;
    double radius;
    int first;  // leaf: first triangle (corners_ index / 3); inner: left child
    int count;  // leaf: triangle count (> 0); inner: minus the right child's index
  };
  int build(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Eigen::Vector3d> corners_;  // 3 per triangle, in tree order
  std::vector<Node> nodes_;
};

}  // namespace evograsp
