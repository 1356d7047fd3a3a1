#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// The exact legality test of the planner, with GraspIt! semantics: two bodies collide when at
// least one pair of their triangles intersects (touching counts); bodies that are merely close
// do not. A mesh lying wholly inside another without any surface crossing is therefore *not*
// reported, exactly as in GraspIt!; callers that can reach such states need an inside test.
//
// FCL lives behind this seam only: nothing here exposes an FCL type.
//
// Thread safety: a const CollisionMesh may be queried from any number of threads at once. The
// queries read the bounding-volume tree and never write to it (checked against FCL 0.7's
// traversal code, and exercised by the unit tests). A CollisionScratch must not be shared
// between threads; keep one per thread.
//
// The collision query keeps FCL's OBBRSS tree and box test but walks the tree itself, with a
// complete separating-axis triangle test at the leaves (plane-side rejection first, explicit
// handling of zero-area triangles). It agreed with fcl::collide on 200k random triangle pairs
// (general, coplanar and sliver) and is 1.3-2.5x faster on the finger/glass benchmark, mostly from
// cached node sizes, the cheap leaf rejection and having no result vector. Distances come from
// fcl::distance unchanged.

// An immutable bounding-volume hierarchy (OBB+RSS) over one rigid mesh, built once. Move-only;
// a moved-from object may only be destroyed or assigned to.
class CollisionMesh {
 public:
  // Throws evograsp::InvalidArgument if the mesh has no triangles, indexes a missing vertex or
  // holds a non-finite coordinate.
  explicit CollisionMesh(const TriangleMesh& mesh);
  ~CollisionMesh();
  CollisionMesh(CollisionMesh&&) noexcept;
  CollisionMesh& operator=(CollisionMesh&&) noexcept;
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;

  std::size_t triangleCount() const;
  std::size_t vertexCount() const;

  // Enclosing sphere of all vertices in the mesh frame; meshesCollide uses it to skip the tree
  // walk for far pairs.
  const Eigen::Vector3d& boundCenter() const;
  double boundRadius() const;

  struct Impl;

 private:
  std::unique_ptr<const Impl> impl_;
  friend const Impl& implOf(const CollisionMesh& mesh);
};

// Per-thread working memory of meshesCollide: the stack of bounding-volume pairs still to visit.
// Reusing it keeps its capacity, so after the first deep query the collision test performs no
// heap allocation at all.
class CollisionScratch {
 public:
  CollisionScratch();
  ~CollisionScratch();
  CollisionScratch(CollisionScratch&&) noexcept;
  CollisionScratch& operator=(CollisionScratch&&) noexcept;
  CollisionScratch(const CollisionScratch&) = delete;
  CollisionScratch& operator=(const CollisionScratch&) = delete;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  friend Impl& implOf(CollisionScratch& scratch);
};

// Exact: true when some triangle of `a` intersects (or touches) some triangle of `b`. Stops at
// the first contact. Poses map each mesh's frame to the world. "Touching" is decided in floating
// point without a tolerance: faces that lie exactly on each other collide, faces a rounding
// error apart may go either way.
bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB, CollisionScratch& scratch);

// Same answer; uses a call-local scratch, so a pair that reaches the tree walk costs one small
// allocation.
bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB);

// True unless the two triangle soups are proven more than `distance_mm` apart: false means every
// point of `a` is farther than `distance_mm` from every point of `b`. Walks the same trees as
// meshesCollide, pruning box pairs that stay apart with one box grown by `distance_mm` (or,
// for distances large against the boxes, whose swept-sphere distance exceeds it), and
// compares exact triangle distances at the leaves; stops at the first pair that comes within the
// distance. Much cheaper than meshDistance when only a threshold matters (proving that a pair
// stays apart while the links move by a bounded amount). Rounding may only err towards true.
//
// `witness`, when given, is a triangle pair (indices into a's and b's triangles, -1 for none)
// tried before the walk, and receives the pair that came within the distance on a true answer:
// a caller asking about the same two meshes again and again in nearby poses mostly gets its
// "within" answer from that one pair.
struct TrianglePair {
  int a = -1, b = -1;
};
bool meshesWithin(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                  const Eigen::Isometry3d& X_WB, double distance_mm, CollisionScratch& scratch,
                  TrianglePair* witness = nullptr);

// The exact closest pair of points of two triangle soups, for contact energies that need it on
// every evaluation: the same tree walk as meshesWithin with the bound shrinking to the best pair
// found so far (branch and bound on the swept-sphere distances), and allocation-free with a
// scratch, unlike meshDistance. `witness` (as for meshesWithin) seeds the bound with a pair
// from a nearby pose and receives the closest pair. The points are in world coordinates; the
// distance is 0 when the surfaces touch or cross (the points are then a common point).
struct ClosestPair {
  double distance = 0.0;
  Eigen::Vector3d p_W_on_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_on_b = Eigen::Vector3d::Zero();
};
ClosestPair meshClosestPair(const CollisionMesh& a, const Eigen::Isometry3d& X_WA,
                            const CollisionMesh& b, const Eigen::Isometry3d& X_WB,
                            CollisionScratch& scratch, TrianglePair* witness = nullptr);

// Exact minimum distance between the two triangle soups, in mm. Never negative: it is 0 as soon
// as the surfaces touch or cross (FCL computes no penetration depth between meshes; faces lying
// on each other may come out as ~1e-16 instead of 0, so compare with a tolerance), and
// positive for one mesh nested inside the other without crossing. The optional outputs receive
// the closest points in world coordinates (when the result is 0 they are some common point of
// the two surfaces, not a meaningful witness pair).
double meshDistance(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                    const Eigen::Isometry3d& X_WB, Eigen::Vector3d* p_W_on_a = nullptr,
                    Eigen::Vector3d* p_W_on_b = nullptr);

// The leaf test of meshesCollide on its own: true when the closed triangles (p0, p1, p2) and
// (q0, q1, q2) share a point, coplanar and zero-area triangles included.
bool trianglesIntersect(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2);
// The same with each triangle's isNearlyDegenerate flag given, as meshes precompute it.
bool trianglesIntersect(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, bool p_degenerate, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2, bool q_degenerate);

}  // namespace evograsp
