#include "core/collision/MeshCollision.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "core/Errors.h"
#include "core/collision/SphereCover.h"
#include "core/geometry/ClosestPoint.h"

namespace evograsp {

struct CollisionMesh::Impl {
  fcl::BVHModel<fcl::OBBRSSd> bvh;
  // bv.size() of every node, cached because the descent rule asks for it at every visit.
  std::vector<double> node_size;
  std::vector<bool> degenerate;  // per triangle: (nearly) zero area, see trianglesTouch
  Sphere bound;
};

struct CollisionScratch::Impl {
  std::vector<std::pair<int, int>> stack;
  std::vector<double> bounds;  // meshClosestPair: each stacked pair's distance lower bound
};

const CollisionMesh::Impl& implOf(const CollisionMesh& mesh) {
  assert(mesh.impl_ && "CollisionMesh used after being moved from");
  return *mesh.impl_;
}

CollisionScratch::Impl& implOf(CollisionScratch& scratch) {
  assert(scratch.impl_ && "CollisionScratch used after being moved from");
  return *scratch.impl_;
}

namespace {

using Vec3 = Eigen::Vector3d;

// True when `axis` separates the two triangles. Touching projections do not separate.
bool separates(const Vec3& axis, const Vec3 (&p)[3], const Vec3 (&q)[3]) {
  const double p0 = axis.dot(p[0]), p1 = axis.dot(p[1]), p2 = axis.dot(p[2]);
  const double q0 = axis.dot(q[0]), q1 = axis.dot(q[1]), q2 = axis.dot(q[2]);
  return std::max({p0, p1, p2}) < std::min({q0, q1, q2}) ||
         std::max({q0, q1, q2}) < std::min({p0, p1, p2});
}

// The longest edge of a (nearly) collinear triangle spans all three corners.
std::pair<Vec3, Vec3> spanOf(const Vec3 (&t)[3]) {
  const double d01 = (t[1] - t[0]).squaredNorm(), d12 = (t[2] - t[1]).squaredNorm(),
               d20 = (t[0] - t[2]).squaredNorm();
  if (d01 >= d12 && d01 >= d20) return {t[0], t[1]};
  if (d12 >= d20) return {t[1], t[2]};
  return {t[2], t[0]};
}

// Squared distance between segments [p0,p1] and [q0,q1], including the point cases.
double segmentSegmentDistance2(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  Vec3 c1, c2;
  return closestPointsOnSegments(p0, p1, q0, q1, c1, c2);
}

// Exact (up to rounding) triangle-triangle intersection, touching included. Separating-axis
// test over a complete axis set: both normals and the nine edge-edge crosses settle every
// non-coplanar pair, the in-plane edge normals n x e settle coplanar ones. A zero-area triangle
// has no usable normal, so the other triangle's in-plane normals to its edges take over; two of
// them are compared by segment distance. Coordinates are taken relative to p[0] by the caller,
// which keeps the projections small and their rounding with them.
bool trianglesTouch(const Vec3 (&p)[3], bool p_degenerate, const Vec3 (&q)[3], bool q_degenerate) {
  if (p_degenerate && q_degenerate) {
    const auto [p0, p1] = spanOf(p);
    const auto [q0, q1] = spanOf(q);
    const double scale = std::max({p0.lpNorm<Eigen::Infinity>(), p1.lpNorm<Eigen::Infinity>(),
                                   q0.lpNorm<Eigen::Infinity>(), q1.lpNorm<Eigen::Infinity>()});
    const double tolerance = 1e-12 * scale;
    return segmentSegmentDistance2(p0, p1, q0, q1) <= tolerance * tolerance;
  }

  const Vec3 e[3] = {p[1] - p[0], p[2] - p[1], p[0] - p[2]};
  const Vec3 f[3] = {q[1] - q[0], q[2] - q[1], q[0] - q[2]};
  const Vec3 n = e[0].cross(e[1]);
  const Vec3 m = f[0].cross(f[1]);

  // Plane-side tests first: they reject most leaf pairs with three dot products each.
  if (!p_degenerate && separates(n, p, q)) return false;
  if (!q_degenerate && separates(m, p, q)) return false;

  for (const Vec3& ei : e)
    for (const Vec3& fj : f)
      if (separates(ei.cross(fj), p, q)) return false;

  // For coplanar triangles n and m are parallel, so either set of in-plane normals would do;
  // both are tested because "coplanar" is only approximately true in floating point.
  if (!p_degenerate)
    for (const Vec3& ei : e)
      if (separates(n.cross(ei), p, q)) return false;
  if (!q_degenerate)
    for (const Vec3& fj : f)
      if (separates(m.cross(fj), p, q)) return false;
  if (p_degenerate)
    for (const Vec3& ei : e)
      if (separates(m.cross(ei), p, q)) return false;
  if (q_degenerate)
    for (const Vec3& fj : f)
      if (separates(n.cross(fj), p, q)) return false;
  return true;
}

// True when the closed triangles p and q (coordinates relative to p[0], as for trianglesTouch)
// come within `distance` of each other. Disjoint triangles are closest at a corner of one and
// the other's face, or at an edge of each, so those fifteen distances settle the rest exactly.
bool trianglesWithin(const Vec3 (&p)[3], bool p_degenerate, const Vec3 (&q)[3], bool q_degenerate,
                     double distance) {
  // Cheap rejections first: the whole of one triangle beyond `distance` from the other's plane.
  const auto beyondPlane = [distance](const Vec3(&t)[3], const Vec3(&u)[3]) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
    const double length = n.norm();
    if (!(length > 0)) return false;
    const double h = distance * length;
    const double s0 = n.dot(u[0] - t[0]), s1 = n.dot(u[1] - t[0]), s2 = n.dot(u[2] - t[0]);
    return (s0 > h && s1 > h && s2 > h) || (s0 < -h && s1 < -h && s2 < -h);
  };
  if (!p_degenerate && beyondPlane(p, q)) return false;
  if (!q_degenerate && beyondPlane(q, p)) return false;
  // Then the edge-edge axes of the separating-axis test, with the same margin: a gap wider than
  // `distance` along any direction keeps the triangles that far apart.
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 axis = (p[(i + 1) % 3] - p[i]).cross(q[(j + 1) % 3] - q[j]);
      const double length = axis.norm();
      if (!(length > 0)) continue;
      const double p0 = axis.dot(p[0]), p1 = axis.dot(p[1]), p2 = axis.dot(p[2]);
      const double q0 = axis.dot(q[0]), q1 = axis.dot(q[1]), q2 = axis.dot(q[2]);
      const double h = distance * length;
      if (std::min({q0, q1, q2}) - std::max({p0, p1, p2}) > h ||
          std::min({p0, p1, p2}) - std::max({q0, q1, q2}) > h)
        return false;
    }
  if (trianglesTouch(p, p_degenerate, q, q_degenerate)) return true;
  const double limit = distance * distance;
  for (int i = 0; i < 3; ++i) {
    if ((closestPointOnTriangle(p[i], q[0], q[1], q[2]) - p[i]).squaredNorm() <= limit) return true;
    if ((closestPointOnTriangle(q[i], p[0], p[1], p[2]) - q[i]).squaredNorm() <= limit) return true;
  }
  Vec3 c1, c2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (closestPointsOnSegments(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3], c1, c2) <= limit)
        return true;
  return false;
}

fcl::Transform3d toFcl(const Eigen::Isometry3d& X) {
  fcl::Transform3d t;
  t.linear() = X.linear();
  t.translation() = X.translation();
  return t;
}

// Triangle ta of a and triangle tb of b in a's frame, shifted so that ta's first corner is the
// origin: the triangle tests then work on small coordinates near the contact, not on the link's.
struct PlacedPair {
  PlacedPair(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b, const Eigen::Matrix3d& R,
             const Vec3& T, int ta, int tb)
      : degenerate_a(a.degenerate[static_cast<std::size_t>(ta)]),
        degenerate_b(b.degenerate[static_cast<std::size_t>(tb)]) {
    const fcl::Triangle& ka = a.bvh.tri_indices[ta];
    const fcl::Triangle& kb = b.bvh.tri_indices[tb];
    const auto& va = a.bvh.vertices;
    const auto& vb = b.bvh.vertices;
    const Vec3 origin = va[ka[0]];
    p[0] = Vec3::Zero();
    p[1] = va[ka[1]] - origin;
    p[2] = va[ka[2]] - origin;
    const Vec3 shift = T - origin;
    for (int i = 0; i < 3; ++i) q[i] = R * vb[kb[i]] + shift;
  }
  Vec3 p[3], q[3];
  bool degenerate_a, degenerate_b;
};

// FCL's descent rule: split the larger volume, or the one that is not a leaf.
void pushChildren(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b, int ia, int ib,
                  const fcl::BVNode<fcl::OBBRSSd>& na, const fcl::BVNode<fcl::OBBRSSd>& nb,
                  std::vector<std::pair<int, int>>& stack) {
  if (nb.isLeaf() || (!na.isLeaf() && a.node_size[static_cast<std::size_t>(ia)] >
                                          b.node_size[static_cast<std::size_t>(ib)])) {
    stack.emplace_back(na.leftChild(), ib);
    stack.emplace_back(na.rightChild(), ib);
  } else {
    stack.emplace_back(ia, nb.leftChild());
    stack.emplace_back(ia, nb.rightChild());
  }
}

// The bounding-volume tree walk both tests share: box pairs `apart` says are apart are skipped,
// `leaf` gets the triangle pairs of the rest and ends the walk (true) when it finds what is
// looked for.
template <typename Apart, typename Leaf>
bool walkTrees(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b,
               std::vector<std::pair<int, int>>& stack, Apart&& apart, Leaf&& leaf) {
  stack.clear();
  stack.emplace_back(0, 0);
  while (!stack.empty()) {
    const auto [ia, ib] = stack.back();
    stack.pop_back();
    const fcl::BVNode<fcl::OBBRSSd>& na = a.bvh.getBV(ia);
    const fcl::BVNode<fcl::OBBRSSd>& nb = b.bvh.getBV(ib);
    if (apart(ia, ib, na, nb)) continue;
    if (na.isLeaf() && nb.isLeaf()) {
      if (leaf(na.primitiveId(), nb.primitiveId())) return true;
      continue;
    }
    pushChildren(a, b, ia, ib, na, nb, stack);
  }
  return false;
}

// The bounding-volume tree walk of FCL's MeshCollisionTraversalNodeOBBRSS (same box test, same
// descent rule: split the larger volume), with our triangle test at the leaves. R, T place b's
// frame in a's.
bool treesTouch(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b,
                const Eigen::Matrix3d& R, const Vec3& T, std::vector<std::pair<int, int>>& stack) {
  return walkTrees(
      a, b, stack,
      [&](int, int, const fcl::BVNode<fcl::OBBRSSd>& na, const fcl::BVNode<fcl::OBBRSSd>& nb) {
        return !fcl::overlap(R, T, na.bv, nb.bv);
      },
      [&](int ta, int tb) {
        const PlacedPair pair(a, b, R, T, ta, tb);
        return trianglesTouch(pair.p, pair.degenerate_a, pair.q, pair.degenerate_b);
      });
}

// Triangle ta of a against triangle tb of b placed by R, T in a's frame.
bool trianglePairWithin(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b,
                        const Eigen::Matrix3d& R, const Vec3& T, int ta, int tb, double distance) {
  const PlacedPair pair(a, b, R, T, ta, tb);
  return trianglesWithin(pair.p, pair.degenerate_a, pair.q, pair.degenerate_b, distance);
}

// True when every point of box b (placed by R, T in a's frame) is farther than `distance` from
// box a. Box a grown by `distance` along each of its axes holds every point that near it, so
// the separating-axis test against the grown box decides; FCL's test widens its projections a
// little, which only errs towards "not apart". Several times cheaper than the swept-sphere
// distance (no square roots, early exits) and, with the exact test at the leaves, the walk's
// answers are the same.
bool boxesApart(const fcl::OBB<double>& a, const fcl::OBB<double>& b, const Eigen::Matrix3d& R,
                const Vec3& T, double distance) {
  const Eigen::Matrix3d R_ab = a.axis.transpose() * (R * b.axis);
  const Vec3 T_ab = a.axis.transpose() * (R * b.To + T - a.To);
  return fcl::obbDisjoint(R_ab, T_ab, Vec3(a.extent + Vec3::Constant(distance)), b.extent);
}

// The walk of treesTouch with the grown boxes of boxesApart instead of plain overlap, and the
// swept-sphere distance when the distance is large against the boxes: a volume pair farther
// apart than `distance` holds no triangle pair within it. Each pair's distance is
// taken when it is split off its parent, so that the nearer child pair is visited first: a "within"
// answer (the common one) then comes after a few descents. Every pair is tested once either way.
bool treesWithin(const CollisionMesh::Impl& a, const CollisionMesh::Impl& b,
                 const Eigen::Matrix3d& R, const Vec3& T, double distance,
                 std::vector<std::pair<int, int>>& stack, TrianglePair* witness) {
  if (witness && witness->a >= 0 && witness->a < a.bvh.num_tris && witness->b >= 0 &&
      witness->b < b.bvh.num_tris &&
      trianglePairWithin(a, b, R, T, witness->a, witness->b, distance))
    return true;
  return walkTrees(
      a, b, stack,
      [&](int ia, int ib, const fcl::BVNode<fcl::OBBRSSd>& na,
          const fcl::BVNode<fcl::OBBRSSd>& nb) {
        if (boxesApart(na.bv.obb, nb.bv.obb, R, T, distance)) return true;
        // A box grown by a distance comparable to its size holds far more than the points
        // that near it; the swept-sphere distance is then worth its cost.
        return distance > 0.25 * std::min(a.node_size[static_cast<std::size_t>(ia)],
                                          b.node_size[static_cast<std::size_t>(ib)]) &&
               fcl::distance(R, T, na.bv, nb.bv) > distance;
      },
      [&](int ta, int tb) {
        if (!trianglePairWithin(a, b, R, T, ta, tb, distance)) return false;
        if (witness) *witness = {ta, tb};
        return true;
      });
}

// Squared distance between the closed triangles p and q (coordinates as for trianglesTouch), with
// the closest points: disjoint triangles are closest at a corner of one and the other's face or
// at an edge of each; crossing ones are 0 apart (a corner of p then stands for the common point).
double triangleDistance2(const Vec3 (&p)[3], bool p_degenerate, const Vec3 (&q)[3],
                         bool q_degenerate, Vec3& on_p, Vec3& on_q) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Vec3 c = closestPointOnTriangle(p[i], q[0], q[1], q[2]);
    const double d2 = (c - p[i]).squaredNorm();
    if (d2 < best) best = d2, on_p = p[i], on_q = c;
    const Vec3 e = closestPointOnTriangle(q[i], p[0], p[1], p[2]);
    const double e2 = (e - q[i]).squaredNorm();
    if (e2 < best) best = e2, on_p = e, on_q = q[i];
  }
  Vec3 c1, c2;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double d2 = closestPointsOnSegments(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3], c1, c2);
      if (d2 < best) best = d2, on_p = c1, on_q = c2;
    }
  if (best > 0.0 && trianglesTouch(p, p_degenerate, q, q_degenerate)) {
    on_q = on_p;
    return 0.0;
  }
  return best;
}

}  // namespace

CollisionMesh::CollisionMesh(const TriangleMesh& mesh) {
  requireValidMesh(mesh, "CollisionMesh");
  auto impl = std::make_unique<Impl>();

  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  impl->degenerate.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& k = mesh.triangles[t];
    triangles.emplace_back(static_cast<std::size_t>(k[0]), static_cast<std::size_t>(k[1]),
                           static_cast<std::size_t>(k[2]));
    impl->degenerate.push_back(
        isNearlyDegenerate(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)));
  }
  if (impl->bvh.beginModel(static_cast<int>(triangles.size()),
                           static_cast<int>(mesh.vertices.size())) != fcl::BVH_OK ||
      impl->bvh.addSubModel(mesh.vertices, triangles) != fcl::BVH_OK ||
      impl->bvh.endModel() != fcl::BVH_OK)
    throw Error("CollisionMesh: FCL failed to build the bounding-volume tree");

  impl->node_size.resize(static_cast<std::size_t>(impl->bvh.getNumBVs()));
  for (int i = 0; i < impl->bvh.getNumBVs(); ++i)
    impl->node_size[static_cast<std::size_t>(i)] = impl->bvh.getBV(i).bv.size();
  impl->bound = boundingSphere(mesh);
  impl_ = std::move(impl);
}

CollisionMesh::~CollisionMesh() = default;
CollisionMesh::CollisionMesh(CollisionMesh&&) noexcept = default;
CollisionMesh& CollisionMesh::operator=(CollisionMesh&&) noexcept = default;

std::size_t CollisionMesh::triangleCount() const {
  return static_cast<std::size_t>(implOf(*this).bvh.num_tris);
}
std::size_t CollisionMesh::vertexCount() const {
  return static_cast<std::size_t>(implOf(*this).bvh.num_vertices);
}
const Eigen::Vector3d& CollisionMesh::boundCenter() const {
  return implOf(*this).bound.center;
}
double CollisionMesh::boundRadius() const {
  return implOf(*this).bound.radius;
}

CollisionScratch::CollisionScratch() : impl_(std::make_unique<Impl>()) {
  // Deep enough for the tree pairs we meet (about depth_a + depth_b entries), so even the first
  // query rarely grows it.
  impl_->stack.reserve(128);
  impl_->bounds.reserve(128);
}
CollisionScratch::~CollisionScratch() = default;
CollisionScratch::CollisionScratch(CollisionScratch&&) noexcept = default;
CollisionScratch& CollisionScratch::operator=(CollisionScratch&&) noexcept = default;

bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB, CollisionScratch& scratch) {
  const CollisionMesh::Impl& ia = implOf(a);
  const CollisionMesh::Impl& ib = implOf(b);
  const double reach = ia.bound.radius + ib.bound.radius;
  if ((X_WA * ia.bound.center - X_WB * ib.bound.center).squaredNorm() > reach * reach) return false;

  const Eigen::Matrix3d R = X_WA.linear().transpose() * X_WB.linear();
  const Vec3 T = X_WA.linear().transpose() * (X_WB.translation() - X_WA.translation());
  return treesTouch(ia, ib, R, T, implOf(scratch).stack);
}

bool meshesCollide(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                   const Eigen::Isometry3d& X_WB) {
  CollisionScratch scratch;
  return meshesCollide(a, X_WA, b, X_WB, scratch);
}

bool meshesWithin(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                  const Eigen::Isometry3d& X_WB, double distance_mm, CollisionScratch& scratch,
                  TrianglePair* witness) {
  const CollisionMesh::Impl& ia = implOf(a);
  const CollisionMesh::Impl& ib = implOf(b);
  const double reach = ia.bound.radius + ib.bound.radius + distance_mm;
  if ((X_WA * ia.bound.center - X_WB * ib.bound.center).squaredNorm() > reach * reach) return false;
  const Eigen::Matrix3d R = X_WA.linear().transpose() * X_WB.linear();
  const Vec3 T = X_WA.linear().transpose() * (X_WB.translation() - X_WA.translation());
  return treesWithin(ia, ib, R, T, distance_mm, implOf(scratch).stack, witness);
}

ClosestPair meshClosestPair(const CollisionMesh& a, const Eigen::Isometry3d& X_WA,
                            const CollisionMesh& b, const Eigen::Isometry3d& X_WB,
                            CollisionScratch& scratch, TrianglePair* witness) {
  const CollisionMesh::Impl& ia = implOf(a);
  const CollisionMesh::Impl& ib = implOf(b);
  const Eigen::Matrix3d R = X_WA.linear().transpose() * X_WB.linear();
  const Vec3 T = X_WA.linear().transpose() * (X_WB.translation() - X_WA.translation());
  double best2 = std::numeric_limits<double>::infinity();
  double best = best2;
  Vec3 on_a = Vec3::Zero(), on_b = Vec3::Zero();  // a's frame
  TrianglePair found;
  const auto tryPair = [&](int ta, int tb) {
    const PlacedPair pair(ia, ib, R, T, ta, tb);
    Vec3 p = Vec3::Zero(), q = Vec3::Zero();
    const double d2 = triangleDistance2(pair.p, pair.degenerate_a, pair.q, pair.degenerate_b, p, q);
    if (d2 >= best2) return false;
    const Vec3 origin = ia.bvh.vertices[ia.bvh.tri_indices[ta][0]];
    best2 = d2;
    best = std::sqrt(d2);
    on_a = p + origin;
    on_b = q + origin;
    found = {ta, tb};
    return d2 == 0.0;  // nothing is closer than touching: the walk may stop
  };
  if (witness && witness->a >= 0 && witness->a < ia.bvh.num_tris && witness->b >= 0 &&
      witness->b < ib.bvh.num_tris)
    tryPair(witness->a, witness->b);
  // Branch and bound, the nearer of each two child pairs first so that the bound shrinks early.
  auto& stack = implOf(scratch).stack;
  auto& bounds = implOf(scratch).bounds;
  stack.clear();
  bounds.clear();
  stack.emplace_back(0, 0);
  bounds.push_back(0.0);
  while (!stack.empty() && best2 > 0.0) {
    const auto [na_index, nb_index] = stack.back();
    const double bound = bounds.back();
    stack.pop_back();
    bounds.pop_back();
    if (bound >= best) continue;
    const fcl::BVNode<fcl::OBBRSSd>& na = ia.bvh.getBV(na_index);
    const fcl::BVNode<fcl::OBBRSSd>& nb = ib.bvh.getBV(nb_index);
    if (na.isLeaf() && nb.isLeaf()) {
      if (tryPair(na.primitiveId(), nb.primitiveId())) break;
      continue;
    }
    std::pair<int, int> first, second;
    if (nb.isLeaf() || (!na.isLeaf() && ia.node_size[static_cast<std::size_t>(na_index)] >
                                            ib.node_size[static_cast<std::size_t>(nb_index)])) {
      first = {na.leftChild(), nb_index};
      second = {na.rightChild(), nb_index};
    } else {
      first = {na_index, nb.leftChild()};
      second = {na_index, nb.rightChild()};
    }
    double d_first =
        fcl::distance(R, T, ia.bvh.getBV(first.first).bv, ib.bvh.getBV(first.second).bv);
    double d_second =
        fcl::distance(R, T, ia.bvh.getBV(second.first).bv, ib.bvh.getBV(second.second).bv);
    if (d_first > d_second) std::swap(first, second), std::swap(d_first, d_second);
    if (d_second < best) stack.push_back(second), bounds.push_back(d_second);
    if (d_first < best) stack.push_back(first), bounds.push_back(d_first);
  }
  if (witness) *witness = found;
  ClosestPair result;
  result.distance = best;
  result.p_W_on_a = X_WA * on_a;
  result.p_W_on_b = X_WA * on_b;
  return result;
}

double meshDistance(const CollisionMesh& a, const Eigen::Isometry3d& X_WA, const CollisionMesh& b,
                    const Eigen::Isometry3d& X_WB, Eigen::Vector3d* p_W_on_a,
                    Eigen::Vector3d* p_W_on_b) {
  const CollisionMesh::Impl& ia = implOf(a);
  const CollisionMesh::Impl& ib = implOf(b);
  const bool want_points = p_W_on_a != nullptr || p_W_on_b != nullptr;
  // rel_err = abs_err = 0: the tree walk prunes only volumes that cannot hold a closer pair,
  // so the result is the exact triangle-soup distance.
  fcl::DistanceRequestd request(want_points);
  request.rel_err = 0.0;
  request.abs_err = 0.0;
  fcl::DistanceResultd result;
  fcl::distance(&ia.bvh, toFcl(X_WA), &ib.bvh, toFcl(X_WB), request, result);
  // FCL leaves the points in world coordinates for BVH pairs (it maps them by tf1 afterwards).
  if (p_W_on_a) *p_W_on_a = result.nearest_points[0];
  if (p_W_on_b) *p_W_on_b = result.nearest_points[1];
  return std::max(0.0, result.min_distance);
}

bool trianglesIntersect(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2) {
  return trianglesIntersect(p0, p1, p2, isNearlyDegenerate(p0, p1, p2), q0, q1, q2,
                            isNearlyDegenerate(q0, q1, q2));
}

bool trianglesIntersect(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, bool p_degenerate, const Eigen::Vector3d& q0,
                        const Eigen::Vector3d& q1, const Eigen::Vector3d& q2, bool q_degenerate) {
  const Vec3 p[3] = {Vec3::Zero(), p1 - p0, p2 - p0};
  const Vec3 q[3] = {q0 - p0, q1 - p0, q2 - p0};
  return trianglesTouch(p, p_degenerate, q, q_degenerate);
}

}  // namespace evograsp
