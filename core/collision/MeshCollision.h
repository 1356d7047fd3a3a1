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

// An immutable bounding-volume hierarchy (OBB+RSS) over one rigid mesh, built once. Move-only;
// a moved-from object may only be destroyed or assigned to.
class CollisionMesh {
 public:
  // Throws std::invalid_argument if the mesh has no triangles or indexes a missing vertex.
  explicit CollisionMesh(const TriangleMesh& mesh);
  ~CollisionMesh();
  CollisionMesh(CollisionMesh&&) noexcept;
  CollisionMesh& operator=(CollisionMesh&&) noexcept;
  CollisionMesh(const CollisionMesh&) = delete;
  CollisionMesh& operator=(const CollisionMesh&) = delete;

  std::size_t triangleCount() const;
  std::size_t vertexCount() const;

  // Enclosing sphere in the mesh frame; meshesCollide uses it to skip FCL for far pairs.
  const Eigen::Vector3d& boundCenter() const;
  double boundRadius() const;

  struct Impl;

 private:
  std::unique_ptr<const Impl> impl_;
  friend const Impl& implOf(const CollisionMesh& mesh);
};

// FCL's request/result objects for one thread, reused across queries. FCL appends the first
// contact it finds to a std::vector inside its result; reusing that result keeps the vector's
// capacity, so after the first hit the collision query performs no heap allocation at all.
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
// the first contact. Poses map each mesh's frame to the world.
bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB, CollisionScratch& scratch);

// Same answer; uses a stack-local FCL result, so a colliding pair costs one small allocation.
bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB);

// Exact minimum distance between the two triangle soups, in mm. Never negative: it is 0 as soon
// as the surfaces touch or cross (FCL computes no penetration depth between meshes), and
// positive for one mesh nested inside the other without crossing. The optional outputs receive
// the closest points in world coordinates (when the result is 0 they are some common point of
// the two surfaces, not a meaningful witness pair).
double meshDistance(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                    const Eigen::Isometry3d& X_WB, Eigen::Vector3d* p_W_on_a = nullptr,
                    Eigen::Vector3d* p_W_on_b = nullptr);

}  // namespace evograsp
