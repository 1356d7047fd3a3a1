#include "core/collision/LinkGapBound.h"

#include <algorithm>
#include <cmath>

#include "core/geometry/TriangleSplit.h"

namespace evograsp {

namespace {

constexpr int kLeafTriangles = 2;
// Rounding in the pose product must not let a sphere claim a gap that is not there.
constexpr double kSlackMm = 1e-7;

}  // namespace

LinkGapBound::LinkGapBound(const TriangleMesh& mesh, double max_edge_mm) {
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    appendSplitTriangle(mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2), max_edge_mm,
                        corners, 16);
  const int triangles = static_cast<int>(corners.size() / 3);
  if (triangles == 0) return;
  nodes_.reserve(static_cast<std::size_t>(2 * triangles));
  build(corners, 0, triangles);
}

// Sorts triangles [begin, end) of `corners` in place and returns the node index.
int LinkGapBound::build(std::vector<Eigen::Vector3d>& corners, int begin, int end) {
  const auto first = corners.begin() + 3 * begin, last = corners.begin() + 3 * end;
  Eigen::Vector3d lo = *first, hi = *first;
  for (auto it = first; it != last; ++it) {
    lo = lo.cwiseMin(*it);
    hi = hi.cwiseMax(*it);
  }
  Node node;
  node.center = 0.5 * (lo + hi);
  node.radius = 0.0;
  for (auto it = first; it != last; ++it)
    node.radius = std::max(node.radius, (*it - node.center).norm());
  node.radius = node.radius * (1.0 + 1e-12) + kSlackMm;
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (end - begin <= kLeafTriangles) return index;
  // Median split of the triangle centroids along the box's longest side.
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  struct Tri {
    Eigen::Vector3d p[3];
  };
  std::vector<Tri> tris(static_cast<std::size_t>(end - begin));
  for (int t = begin; t < end; ++t)
    for (int k = 0; k < 3; ++k)
      tris[static_cast<std::size_t>(t - begin)].p[k] = corners[static_cast<std::size_t>(3 * t + k)];
  const auto mid = tris.begin() + (end - begin) / 2;
  std::nth_element(tris.begin(), mid, tris.end(), [axis](const Tri& a, const Tri& b) {
    return a.p[0][axis] + a.p[1][axis] + a.p[2][axis] < b.p[0][axis] + b.p[1][axis] + b.p[2][axis];
  });
  for (int t = begin; t < end; ++t)
    for (int k = 0; k < 3; ++k)
      corners[static_cast<std::size_t>(3 * t + k)] = tris[static_cast<std::size_t>(t - begin)].p[k];
  const int split_at = begin + (end - begin) / 2;
  const int left = build(corners, begin, split_at);
  const int right = build(corners, split_at, end);
  nodes_[static_cast<std::size_t>(index)].left = left;
  nodes_[static_cast<std::size_t>(index)].right = right;
  return index;
}

double LinkGapBound::lowerBound(const Eigen::Isometry3d& X_OL, const MeshDistanceField& field,
                                double enough) const {
  if (nodes_.empty()) return enough;
  // Branch and bound: a sphere holds nothing closer than its centre's distance minus its
  // radius. `best` only ever drops to a leaf's bound, so the answer is the smallest leaf bound
  // below `enough`, or `enough`.
  double best = enough;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    const Eigen::Vector3d c = X_OL * node.center;
    if (field.distanceLowerBound(c) - node.radius >= best) continue;
    const double bound = field.distance(c) - node.radius;
    if (bound >= best) continue;
    if (node.left < 0) {
      best = bound;
      if (best <= 0) return 0.0;
      continue;
    }
    // The depth of a median split stays far below the stack size.
    stack[top++] = node.right;
    stack[top++] = node.left;
  }
  return std::max(0.0, best);
}

}  // namespace evograsp
