#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/geometry/MeshDistanceField.h"
#include "core/geometry/TriangleBins.h"
#include "core/geometry/TriangleMesh.h"

namespace evograsp {

class ByteReader;
class ByteWriter;

// Per-thread buffers of SurfaceSphereTree queries; reused so queries do not allocate.
struct SphereTreeScratch {
  // Per target triangle, the query epoch in which it was last tested: a triangle listed in
  // several cells is tested once per link triangle. Shared by every target mesh (sized for the
  // largest), so it is allocated once per scratch.
  std::vector<std::uint32_t> tested;
  std::uint32_t epoch = 0;
};

// A binary tree of bounding spheres (and oriented boxes) over one mesh's triangles, for the
// exact link-versus-object test against an object's distance field. A subtree is skipped when
// the field proves the object surface is farther than the subtree's sphere, or when its box lies
// strictly on one side of the object's planar slab in every bin cell it overlaps (a link lying
// nearly flush on the surface); at the leaves each remaining triangle is tested exactly against
// the object triangles its slabs cannot rule out. The answer is the brute-force
// one — "does some triangle pair intersect (touching counts)" — which is FCL's collide answer,
// but near contact it costs a few descents instead of a walk along the whole contact region.
class SurfaceSphereTree {
 public:
  // Triangles longer than `max_edge_mm` are split (for the tree only; the surface is the same)
  // so that a leaf near the object reaches only a handful of object triangles.
  explicit SurfaceSphereTree(const TriangleMesh& mesh, double max_edge_mm = 4.0);

  // The byte image for the build cache, and back. fromBytes checks every index and the tree's
  // depth against the image and throws CacheFormatError on a mismatch, so a damaged image never
  // yields a tree whose walk leaves its arrays or its stack. writeBytes(fromBytes(image)) ==
  // image.
  void writeBytes(ByteWriter& out) const;
  static SurfaceSphereTree fromBytes(ByteReader& in);

  // True when a triangle of this mesh, posed by X_OM in the field's frame, intersects or touches
  // a triangle of the field's mesh.
  // `bins` holds the same object mesh as `field`.
  bool touches(const Eigen::Isometry3d& X_OM, const MeshDistanceField& field,
               const TriangleBins& bins, SphereTreeScratch& scratch) const;

  std::size_t nodeCount() const { return nodes_.size(); }
  std::size_t leafTriangleCount() const { return corners_.size() / 3; }

  // A lower bound of the distance between this mesh (posed by X_OM) and the field's surface:
  // 0 when they may touch. Used to take certified-safe steps when moving a link.
  double distanceLowerBound(const Eigen::Isometry3d& X_OM, const MeshDistanceField& field) const;

  // Calls f(p0, p1, p2) with the posed corners of every (split) triangle that may come within
  // `margin` of the field's surface; the others are provably farther. For contact finding.
  template <typename F>
  void forEachTriangleNear(const Eigen::Isometry3d& X_OM, const MeshDistanceField& field,
                           double margin, F&& f) const {
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
      if (field.distanceLowerBound(X_OM * node.center()) > node.radius + margin) continue;
      if (node.count > 0) {
        for (int t = node.first; t < node.first + node.count; ++t)
          f(X_OM * corners_[static_cast<std::size_t>(3 * t)],
            X_OM * corners_[static_cast<std::size_t>(3 * t + 1)],
            X_OM * corners_[static_cast<std::size_t>(3 * t + 2)]);
        continue;
      }
      stack[top++] = -node.count;
      stack[top++] = node.first;
    }
  }

 private:
  SurfaceSphereTree() = default;  // for fromBytes
  // One cache line per node: near contact a query visits a few hundred nodes of a tree of
  // megabytes, each a likely cache miss, so the sphere and the box it tests share a line.
  // Stored in float, rounded outwards: the sphere and the box still enclose the node's (double)
  // triangles. The sphere is centred on the box.
  struct alignas(64) Node {
    float c[3];
    float radius;
    // The box c + edges * s, |s_i| <= 1: edge k = (edges[3k], edges[3k+1], edges[3k+2]), the
    // principal axes scaled by the half extents. Flat patches give thin boxes, which clear a
    // nearly flush object surface where the sphere cannot.
    float edges[9];
    int first;  // leaf: first triangle (corners_ index / 3); inner: left child
    int count;  // leaf: triangle count (> 0); inner: minus the right child's index
    Eigen::Vector3d center() const {
      return Eigen::Vector3d(static_cast<double>(c[0]), static_cast<double>(c[1]),
                             static_cast<double>(c[2]));
    }
    Eigen::Matrix3d edgeMatrix() const {
      Eigen::Matrix3d e;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) e(i, k) = static_cast<double>(edges[3 * k + i]);
      return e;
    }
  };
  int build(int begin, int end, std::vector<Eigen::Vector3d>& centroids);

  std::vector<Eigen::Vector3d> corners_;  // 3 per triangle, in tree order
  std::vector<char> degenerate_;          // isNearlyDegenerate per triangle, in tree order
  std::vector<Node> nodes_;
};

}  // namespace evograsp
