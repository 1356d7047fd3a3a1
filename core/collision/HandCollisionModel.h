#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/collision/MeshCollision.h"
#include "core/collision/SphereCover.h"
#include "core/collision/SurfaceSphereTree.h"
#include "core/geometry/MeshDistanceField.h"
#include "core/model/HandModel.h"

namespace evograsp {

class BuildCache;

struct HandCollisionOptions {
  // Radius of the spheres that cover each link's surface for culling. Smaller spheres cull
  // closer to the surface but cost more queries per link.
  double cover_radius_mm = 6.0;
  // Link pairs closer than this in the loaded posture never collide (GraspIt!'s contact
  // threshold): they touch by design, like a knuckle and its palm socket.
  double contact_threshold_mm = 0.2;
};

// One thread's buffers for HandCollisionModel queries.
struct HandCollisionScratch {
  CollisionScratch tree_walk;
  SphereTreeScratch sphere_tree;
  // The link and self pair that last made legal() fail, tried first next time: successive
  // states of one thread (a population, a neighbourhood) tend to collide in the same place.
  // Only the order of the checks depends on them, never the answer.
  int last_object_link = -1;
  int last_self_pair = -1;
};

// Which links interpenetrate something, for reports. Bit l of each mask is link l.
struct CollisionReport {
  std::uint64_t with_object = 0;
  std::uint64_t with_hand = 0;
  std::vector<std::pair<int, int>> link_pairs;
  bool any() const { return with_object != 0 || with_hand != 0; }
};

// Immutable collision data of one hand and one object: a bounding-volume tree per link and for
// the object, sphere covers for culling, and the link pairs that may collide with each other
// (GraspIt!'s rules: not within one chain, not a chain's first link with the palm, not pairs the
// file disables, not pairs already touching in the loaded posture). Share it between threads;
// each thread brings its own CollisionScratch.
//
// Legality is exact in FCL's sense (a triangle of one body intersects a triangle of the other).
// The culling only skips a pair when a distance bound or a slab certificate proves no triangle
// pair can meet, so its answers are FCL's answers. Self pairs whose larger link is finely meshed
// or much larger than the other are tested like the object (the smaller link's sphere tree
// against the larger link's own distance bounds and slab bins); the rest use the tree walk.
class HandCollisionModel {
 public:
  // The link trees, the object's bins and the self-pair targets' fields come from `cache` when
  // it holds them (null: built here).
  HandCollisionModel(const HandModel& hand, const TriangleMesh& object_mesh,
                     HandCollisionOptions options = {}, const BuildCache* cache = nullptr);

  // True when no link interpenetrates the object or another link. X_OH is the hand in the
  // object frame, X_HL the link poses in the hand frame. `field` is the object's distance field.
  bool legal(const Eigen::Isometry3d& X_OH, const std::vector<Eigen::Isometry3d>& X_HL,
             const MeshDistanceField& field, HandCollisionScratch& scratch) const;
  // legal() in its two halves (legal() is clearOfObject && clearOfSelf), for callers with work
  // in between: the evaluator looks up which self pairs it may skip only once the object test
  // has passed.
  bool clearOfObject(const Eigen::Isometry3d& X_OH, const std::vector<Eigen::Isometry3d>& X_HL,
                     const MeshDistanceField& field, HandCollisionScratch& scratch) const;
  // Self pairs p < 64 with bit p of `skip` set are not tested: the caller has proven them apart
  // (SelfCollisionCells), so the answer is the full test's.
  bool clearOfSelf(const std::vector<Eigen::Isometry3d>& X_HL, HandCollisionScratch& scratch,
                   std::uint64_t skip = 0) const;

  // Same test, but visits every pair and says which collide.
  CollisionReport report(const Eigen::Isometry3d& X_OH, const std::vector<Eigen::Isometry3d>& X_HL,
                         HandCollisionScratch& scratch) const;

  // With a field: the sphere-tree test; without: the bounding-volume tree walk (the reference).
  bool linkHitsObject(int link, const Eigen::Isometry3d& X_OL, const MeshDistanceField* field,
                      HandCollisionScratch& scratch) const;
  // The bounding-volume tree walk of a self-collision pair (the reference, used by report()).
  bool linksCollide(int a, int b, const std::vector<Eigen::Isometry3d>& X_HL,
                    HandCollisionScratch& scratch) const;
  // The same answer for self_pairs()[pair] through the culled path legal() uses: one link's
  // sphere tree against the other link's distance bounds and slab bins.
  bool selfPairTouches(std::size_t pair, const std::vector<Eigen::Isometry3d>& X_HL,
                       HandCollisionScratch& scratch) const;

  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }
  const CollisionMesh& objectMesh() const { return object_; }
  const CollisionMesh& linkMesh(int link) const {
    return links_[static_cast<std::size_t>(link)].mesh;
  }
  bool linkCollides(int link) const { return links_[static_cast<std::size_t>(link)].collides; }
  const Sphere& linkBound(int link) const { return links_[static_cast<std::size_t>(link)].bound; }
  const SurfaceSphereTree& linkTree(int link) const {
    return links_[static_cast<std::size_t>(link)].tree;
  }
  const TriangleBins& objectBins() const { return object_bins_; }
  // A lower bound of the gap between a link at X_OL and the object (0 when they may touch).
  double linkDistanceLowerBound(int link, const Eigen::Isometry3d& X_OL,
                                const MeshDistanceField& field) const;

 private:
  struct LinkData {
    CollisionMesh mesh;
    SurfaceSphereTree tree;
    Sphere bound;  // link frame
    bool collides = true;
    // Built only for links that are the target side of some self pair.
    std::unique_ptr<const MeshDistanceField> field;
    std::unique_ptr<const TriangleBins> bins;
  };
  struct PairPlan {
    int target, probe;  // probe's tree is walked against target's field and bins
  };
  std::vector<LinkData> links_;
  std::vector<PairPlan> pair_plans_;  // parallel to self_pairs_
  CollisionMesh object_;
  TriangleBins object_bins_;
  std::vector<std::pair<int, int>> self_pairs_;
};

}  // namespace evograsp
