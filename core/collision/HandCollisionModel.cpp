#include "core/collision/HandCollisionModel.h"

#include <algorithm>
#include <set>

#include "core/Errors.h"
#include "core/kinematics/HandState.h"

namespace evograsp {

namespace {
// Bodies farther apart than their bounding radii cannot share a point; the small slack keeps
// rounding in the transforms from skipping a pair that exactly touches.
constexpr double kCullSlackMm = 1e-6;
}  // namespace

HandCollisionModel::HandCollisionModel(const HandModel& hand, const TriangleMesh& object_mesh,
                                       HandCollisionOptions options)
    : object_(object_mesh), object_bins_(object_mesh) {
  if (hand.linkCount() > 64)
    throw InvalidArgument(hand.source_file + ": hands with more than 64 links are not supported");
  links_.reserve(hand.links.size());
  for (const Link& link : hand.links) {
    LinkData data{CollisionMesh(link.mesh), SurfaceSphereTree(link.mesh), boundingSphere(link.mesh),
                  link.collides};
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
  return meshesCollide(data.mesh, X_OL, object_, Eigen::Isometry3d::Identity(),
                       scratch.tree_walk);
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

bool HandCollisionModel::legal(const Eigen::Isometry3d& X_OH,
                               const std::vector<Eigen::Isometry3d>& X_HL,
                               const MeshDistanceField& field, HandCollisionScratch& scratch) const {
  // Object first: in a converged population most illegal states touch the object.
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (linkHitsObject(static_cast<int>(l), X_OH * X_HL[l], &field, scratch)) return false;
  for (const auto& [a, b] : self_pairs_)
    if (linksCollide(a, b, X_HL, scratch)) return false;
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
