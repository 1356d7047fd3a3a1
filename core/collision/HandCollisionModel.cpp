#include "core/collision/HandCollisionModel.h"

#include <algorithm>
#include <set>

#include "core/Errors.h"
#include "core/cache/CachedCollisionData.h"
#include "core/cache/CachedDistanceField.h"
#include "core/kinematics/HandState.h"

namespace evograsp {

namespace {
// Bodies farther apart than their bounding radii cannot share a point; the small slack keeps
// rounding in the transforms from skipping a pair that exactly touches.
constexpr double kCullSlackMm = 1e-6;
// Self-collision targets are small meshes tested at short range: a modest grid keeps their
// build to milliseconds and their memory to a few MB, and beyond its margin the bound falls back
// to the distance to the mesh box.
constexpr double kLinkFieldCellMm = 4.0;
constexpr double kLinkFieldMarginMm = 4.0;
constexpr double kLinkBinCellMm = 3.0;
constexpr double kObjectBinCellMm = 2.0;
constexpr double kLinkTreeMaxEdgeMm = 4.0;
constexpr std::size_t kGridTargetRatio = 2;
constexpr std::size_t kFineSplitRatio = 4;
}  // namespace

HandCollisionModel::HandCollisionModel(const HandModel& hand, const TriangleMesh& object_mesh,
                                       HandCollisionOptions options, const BuildCache* cache)
    : object_(object_mesh), object_bins_(cachedTriangleBins(object_mesh, kObjectBinCellMm, cache)) {
  if (hand.linkCount() > 64)
    throw InvalidArgument(hand.source_file + ": hands with more than 64 links are not supported");
  links_.reserve(hand.links.size());
  for (const Link& link : hand.links) {
    LinkData data{CollisionMesh(link.mesh),
                  cachedSphereTree(link.mesh, kLinkTreeMaxEdgeMm, cache),
                  boundingSphere(link.mesh),
                  link.collides,
                  nullptr,
                  nullptr};
    links_.push_back(std::move(data));
  }

  std::set<std::pair<int, int>> disabled;
  for (auto [a, b] : hand.disabled_collisions) disabled.insert({std::min(a, b), std::max(a, b)});

  HandState state(hand);
  Eigen::VectorXd rest(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i)
    rest[i] = hand.dofs[static_cast<std::size_t>(i)].default_value;
  setDofValues(hand, rest, state);

  for (int a = 0; a < hand.linkCount(); ++a) {
    for (int b = a + 1; b < hand.linkCount(); ++b) {
      const Link& la = hand.links[static_cast<std::size_t>(a)];
      const Link& lb = hand.links[static_cast<std::size_t>(b)];
      if (!la.collides || !lb.collides) continue;
      if (la.chain >= 0 && la.chain == lb.chain) continue;
      if (la.chain < 0 && lb.index == 0) continue;  // a chain's base link sits on the palm
      if (disabled.count({a, b})) continue;
      const double gap = meshDistance(linkMesh(a), state.X_HL[static_cast<std::size_t>(a)],
                                      linkMesh(b), state.X_HL[static_cast<std::size_t>(b)]);
      if (gap <= options.contact_threshold_mm) continue;  // touching in the loaded posture
      self_pairs_.emplace_back(a, b);
    }
  }

  // The larger mesh is the target: its grids are searched, the smaller one's tree is walked.
  // That pays off for finely meshed links and when the target is much larger (a palm against a
  // finger link). Coarse meshes of long triangles (Barrett's links: ~60 pieces per triangle
  // once split for the tree) of similar size are faster with the tree walk.
  for (const auto& [a, b] : self_pairs_) {
    const bool a_larger = linkMesh(a).triangleCount() >= linkMesh(b).triangleCount();
    const PairPlan plan{a_larger ? a : b, a_larger ? b : a};
    pair_plans_.push_back(plan);
    const LinkData& probe = links_[static_cast<std::size_t>(plan.probe)];
    const bool fine_probe =
        probe.tree.leafTriangleCount() < kFineSplitRatio * linkMesh(plan.probe).triangleCount();
    const bool larger_target = linkMesh(plan.target).triangleCount() >=
                               kGridTargetRatio * linkMesh(plan.probe).triangleCount();
    if (!fine_probe && !larger_target) {
      pair_plans_.back().target = -1;
      continue;
    }
    LinkData& target = links_[static_cast<std::size_t>(plan.target)];
    if (!target.field) {
      const TriangleMesh& mesh = hand.links[static_cast<std::size_t>(plan.target)].mesh;
      MeshDistanceFieldOptions field_options;
      field_options.cell_mm = kLinkFieldCellMm;
      field_options.margin_mm = kLinkFieldMarginMm;
      field_options.coarse_margin_mm = 0;  // no outer grid
      target.field = cachedDistanceField(mesh, field_options, cache);
      target.bins =
          std::make_unique<const TriangleBins>(cachedTriangleBins(mesh, kLinkBinCellMm, cache));
    }
  }
}

bool HandCollisionModel::linkHitsObject(int link, const Eigen::Isometry3d& X_OL,
                                        const MeshDistanceField* field,
                                        HandCollisionScratch& scratch) const {
  const LinkData& data = links_[static_cast<std::size_t>(link)];
  if (!data.collides) return false;
  if (field) {
    // An unsigned surface distance larger than a sphere's radius proves the sphere's part of the
    // link surface meets no object triangle.
    if (field->distanceLowerBound(X_OL * data.bound.center) > data.bound.radius + kCullSlackMm)
      return false;
    return data.tree.touches(X_OL, *field, object_bins_, scratch.sphere_tree);
  }
  return meshesCollide(data.mesh, X_OL, object_, Eigen::Isometry3d::Identity(), scratch.tree_walk);
}

bool HandCollisionModel::linksCollide(int a, int b, const std::vector<Eigen::Isometry3d>& X_HL,
                                      HandCollisionScratch& scratch) const {
  const LinkData& da = links_[static_cast<std::size_t>(a)];
  const LinkData& db = links_[static_cast<std::size_t>(b)];
  const Eigen::Isometry3d& Xa = X_HL[static_cast<std::size_t>(a)];
  const Eigen::Isometry3d& Xb = X_HL[static_cast<std::size_t>(b)];
  const Eigen::Vector3d ca = Xa * da.bound.center, cb = Xb * db.bound.center;
  const double reach = da.bound.radius + db.bound.radius + kCullSlackMm;
  if ((ca - cb).squaredNorm() > reach * reach) return false;
  return meshesCollide(da.mesh, Xa, db.mesh, Xb, scratch.tree_walk);
}

bool HandCollisionModel::selfPairTouches(std::size_t pair,
                                         const std::vector<Eigen::Isometry3d>& X_HL,
                                         HandCollisionScratch& scratch) const {
  const PairPlan& plan = pair_plans_[pair];
  const auto [a, b] = self_pairs_[pair];
  const LinkData& da = links_[static_cast<std::size_t>(a)];
  const LinkData& db = links_[static_cast<std::size_t>(b)];
  const Eigen::Isometry3d& Xa = X_HL[static_cast<std::size_t>(a)];
  const Eigen::Isometry3d& Xb = X_HL[static_cast<std::size_t>(b)];
  const double reach = da.bound.radius + db.bound.radius + kCullSlackMm;
  if ((Xa * da.bound.center - Xb * db.bound.center).squaredNorm() > reach * reach) return false;
  if (plan.target < 0) return meshesCollide(da.mesh, Xa, db.mesh, Xb, scratch.tree_walk);
  const LinkData& probe = links_[static_cast<std::size_t>(plan.probe)];
  const LinkData& target = links_[static_cast<std::size_t>(plan.target)];
  const Eigen::Isometry3d& Xt = X_HL[static_cast<std::size_t>(plan.target)];
  const Eigen::Isometry3d& Xp = X_HL[static_cast<std::size_t>(plan.probe)];
  return probe.tree.touches(Xt.inverse(Eigen::Isometry) * Xp, *target.field, *target.bins,
                            scratch.sphere_tree);
}

bool HandCollisionModel::legal(const Eigen::Isometry3d& X_OH,
                               const std::vector<Eigen::Isometry3d>& X_HL,
                               const MeshDistanceField& field,
                               HandCollisionScratch& scratch) const {
  return clearOfObject(X_OH, X_HL, field, scratch) && clearOfSelf(X_HL, scratch);
}

bool HandCollisionModel::clearOfObject(const Eigen::Isometry3d& X_OH,
                                       const std::vector<Eigen::Isometry3d>& X_HL,
                                       const MeshDistanceField& field,
                                       HandCollisionScratch& scratch) const {
  // Object first: in a converged population most illegal states touch the object.
  // A scratch may have served another hand: its hints are used only when they fit this one.
  const int last_link = scratch.last_object_link;
  if (last_link >= 0 && static_cast<std::size_t>(last_link) < links_.size() &&
      linkHitsObject(last_link, X_OH * X_HL[static_cast<std::size_t>(last_link)], &field, scratch))
    return false;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    if (static_cast<int>(l) == last_link) continue;
    if (linkHitsObject(static_cast<int>(l), X_OH * X_HL[l], &field, scratch)) {
      scratch.last_object_link = static_cast<int>(l);
      return false;
    }
  }
  return true;
}

bool HandCollisionModel::clearOfSelf(const std::vector<Eigen::Isometry3d>& X_HL,
                                     HandCollisionScratch& scratch, std::uint64_t skip) const {
  const auto skipped = [skip](std::size_t pair) { return pair < 64 && ((skip >> pair) & 1u); };
  const int last_pair = scratch.last_self_pair;
  if (last_pair >= 0 && static_cast<std::size_t>(last_pair) < pair_plans_.size() &&
      !skipped(static_cast<std::size_t>(last_pair)) &&
      selfPairTouches(static_cast<std::size_t>(last_pair), X_HL, scratch))
    return false;
  for (std::size_t pair = 0; pair < pair_plans_.size(); ++pair) {
    if (static_cast<int>(pair) == last_pair || skipped(pair)) continue;
    if (selfPairTouches(pair, X_HL, scratch)) {
      scratch.last_self_pair = static_cast<int>(pair);
      return false;
    }
  }
  return true;
}

CollisionReport HandCollisionModel::report(const Eigen::Isometry3d& X_OH,
                                           const std::vector<Eigen::Isometry3d>& X_HL,
                                           HandCollisionScratch& scratch) const {
  CollisionReport r;
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (linkHitsObject(static_cast<int>(l), X_OH * X_HL[l], nullptr, scratch))
      r.with_object |= std::uint64_t{1} << l;
  for (const auto& [a, b] : self_pairs_)
    if (linksCollide(a, b, X_HL, scratch)) {
      r.with_hand |= (std::uint64_t{1} << a) | (std::uint64_t{1} << b);
      r.link_pairs.emplace_back(a, b);
    }
  return r;
}

}  // namespace evograsp
