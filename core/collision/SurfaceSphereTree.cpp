#include "core/collision/SurfaceSphereTree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "core/collision/MeshCollision.h"
#include "core/collision/SphereCover.h"
#include "core/geometry/TriangleSplit.h"

namespace evograsp {

namespace {
constexpr int kLeafSize = 2;
constexpr int kStackSize = 128;
// Rounding in the pose product must not skip a pair that exactly touches.
constexpr double kSlackMm = 1e-7;
// A box spanning more cells than this is cheaper to split than to check against every slab.
constexpr int kMaxBoxCells = 27;
// Only nodes of at most this many bin cells in radius try the slab test.
constexpr double kMaxBoxRadiusCells = 1.5;
}  // namespace

SurfaceSphereTree::SurfaceSphereTree(const TriangleMesh& mesh, double max_edge_mm) {
  requireValidMesh(mesh, "SurfaceSphereTree");
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    appendSplitTriangle(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), max_edge_mm,
                        corners_);
  const std::size_t n = corners_.size() / 3;
  std::vector<Eigen::Vector3d> centroids(n);
  for (std::size_t t = 0; t < n; ++t)
    centroids[t] = (corners_[3 * t] + corners_[3 * t + 1] + corners_[3 * t + 2]) / 3.0;
  nodes_.reserve(2 * n);
  build(0, static_cast<int>(n), centroids);
  degenerate_.resize(n);
  for (std::size_t t = 0; t < n; ++t)
    degenerate_[t] = isNearlyDegenerate(corners_[3 * t], corners_[3 * t + 1], corners_[3 * t + 2]);
}

// Sorts triangles [begin, end) in place (corners_ and centroids together) and returns the node.
int SurfaceSphereTree::build(int begin, int end, std::vector<Eigen::Vector3d>& centroids) {
  Aabb box;
  for (int t = begin; t < end; ++t)
    for (int k = 0; k < 3; ++k) box.extend(corners_[static_cast<std::size_t>(3 * t + k)]);
  const auto corner = [&](int i) -> const Eigen::Vector3d& {
    return corners_[static_cast<std::size_t>(i)];
  };
  Node node{};
  node.first = begin;
  node.count = end - begin;
  {
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (int i = 3 * begin; i < 3 * end; ++i) {
      const Eigen::Vector3d d = corner(i) - box.center();
      covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Matrix3d axes = solver.eigenvectors();
    axes.col(0).normalize();
    axes.col(1) = (axes.col(1) - axes.col(0).dot(axes.col(1)) * axes.col(0)).normalized();
    axes.col(2) = axes.col(0).cross(axes.col(1));
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
    for (int i = 3 * begin; i < 3 * end; ++i) {
      const Eigen::Vector3d s = axes.transpose() * corner(i);
      lo = lo.cwiseMin(s);
      hi = hi.cwiseMax(s);
    }
    const Eigen::Vector3f cf = (axes * (0.5 * (lo + hi))).cast<float>();
    for (int k = 0; k < 3; ++k) node.c[k] = cf[k];
    const Eigen::Vector3d c = node.center();
    // The float centre and edges describe a slightly different box than the double ones: the
    // half extents are measured from the rounded centre, and then grown until the box of the
    // rounded edges provably holds every corner.
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    double radius = 0;
    for (int i = 3 * begin; i < 3 * end; ++i) {
      half = half.cwiseMax((axes.transpose() * (corner(i) - c)).cwiseAbs());
      radius = std::max(radius, (corner(i) - c).norm());
    }
    half = half.array() * (1.0 + 1e-12) + kSlackMm;
    for (double grow = 1.0;; grow *= 1.0 + 1e-6) {
      const Eigen::Matrix3f ef = (axes * (grow * half).asDiagonal()).cast<float>();
      const Eigen::Matrix3d e = ef.cast<double>();
      const Eigen::Matrix3d inverse = e.inverse();
      bool holds = inverse.allFinite();
      for (int i = 3 * begin; holds && i < 3 * end; ++i)
        holds = (inverse * (corner(i) - c)).cwiseAbs().maxCoeff() <= 1.0 - 1e-9;
      if (holds) {
        for (int k = 0; k < 3; ++k)
          for (int j = 0; j < 3; ++j) node.edges[3 * k + j] = ef(j, k);
        break;
      }
      half = half.array() + 1e-9 * half.maxCoeff() + kSlackMm;
    }
    const double needed = radius * (1.0 + 1e-12) + kSlackMm;
    float r = static_cast<float>(needed);
    if (static_cast<double>(r) < needed) r = std::nextafter(r, INFINITY);
    node.radius = r;
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafSize) {
    nodes_[static_cast<std::size_t>(index)].first = begin;
    nodes_[static_cast<std::size_t>(index)].count = end - begin;
    return index;
  }
  // Median split of the centroids along the longest side.
  Aabb cbox;
  for (int t = begin; t < end; ++t) cbox.extend(centroids[static_cast<std::size_t>(t)]);
  int axis = 0;
  cbox.size().maxCoeff(&axis);
  std::vector<int> order(static_cast<std::size_t>(end - begin));
  std::iota(order.begin(), order.end(), begin);
  const auto mid = order.begin() + (end - begin) / 2;
  std::nth_element(order.begin(), mid, order.end(), [&](int a, int b) {
    return centroids[static_cast<std::size_t>(a)][axis] <
           centroids[static_cast<std::size_t>(b)][axis];
  });
  std::vector<Eigen::Vector3d> corners(order.size() * 3), cents(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto t = static_cast<std::size_t>(order[i]);
    for (std::size_t k = 0; k < 3; ++k) corners[3 * i + k] = corners_[3 * t + k];
    cents[i] = centroids[t];
  }
  std::copy(corners.begin(), corners.end(), corners_.begin() + 3 * begin);
  std::copy(cents.begin(), cents.end(), centroids.begin() + begin);
  const int split = begin + (end - begin) / 2;
  nodes_[static_cast<std::size_t>(index)].count = 0;
  const int left = static_cast<int>(nodes_.size());
  build(begin, split, centroids);
  const int right = build(split, end, centroids);
  nodes_[static_cast<std::size_t>(index)].first = left;
  nodes_[static_cast<std::size_t>(index)].count = -right;  // inner: -(right child index)
  return index;
}

bool SurfaceSphereTree::touches(const Eigen::Isometry3d& X_OM, const MeshDistanceField& field,
                                const TriangleBins& bins, SphereTreeScratch& scratch) const {
  // Sized for the largest mesh met so far and shared by all of them: stamps only ever compare
  // equal to the current epoch, which no earlier query used.
  if (scratch.tested.size() < bins.triangleCount()) {
    scratch.tested.assign(bins.triangleCount(), 0);
    scratch.epoch = 0;
  }
  int stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const auto index = static_cast<std::size_t>(stack[--top]);
    const Node& node = nodes_[index];
    const Eigen::Vector3d c = X_OM * node.center();
    if (field.tightLowerBound(c) > node.radius) continue;
    // Boxes much larger than a bin cell span too many cells, or meet a curved part of the
    // surface, to pass the slab test (near contact under 15 % do, for some 300 instructions
    // each): their children are tested instead.
    if (node.radius <= kMaxBoxRadiusCells * bins.cellMm()) {
      if (bins.boxClear(c, X_OM.linear() * node.edgeMatrix(), kMaxBoxCells)) continue;
    }
    if (node.count > 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const Eigen::Vector3d p0 = X_OM * corners_[static_cast<std::size_t>(3 * t)];
        const Eigen::Vector3d p1 = X_OM * corners_[static_cast<std::size_t>(3 * t + 1)];
        const Eigen::Vector3d p2 = X_OM * corners_[static_cast<std::size_t>(3 * t + 2)];
        if (++scratch.epoch == 0) {  // wrapped: forget every stamp
          std::fill(scratch.tested.begin(), scratch.tested.end(), 0);
          scratch.epoch = 1;
        }
        const std::uint32_t epoch = scratch.epoch;
        const bool degenerate = degenerate_[static_cast<std::size_t>(t)] != 0;
        const bool clear = bins.forEachTouchable(p0, p1, p2, kSlackMm, [&](int o) {
          std::uint32_t& stamp = scratch.tested[static_cast<std::size_t>(o)];
          if (stamp == epoch) return true;
          stamp = epoch;
          return !trianglesIntersect(p0, p1, p2, degenerate, bins.corner(o, 0), bins.corner(o, 1),
                                     bins.corner(o, 2), bins.degenerate(o));
        });
        if (!clear) return true;
      }
      continue;
    }
    // The median split bounds the depth by log2(triangles) + 1, far below the stack size.
    assert(top + 2 <= kStackSize);
    // The left child follows its parent in memory; the right one is far off, and fetching it
    // now overlaps that miss with the walk of the left subtree.
    __builtin_prefetch(&nodes_[static_cast<std::size_t>(-node.count)]);
    stack[top++] = -node.count;  // right
    stack[top++] = node.first;   // left, visited first
  }
  return false;
}

}  // namespace evograsp
