// Distance bounds between hand links and the object, for motion in certified-safe steps (grasp
// execution) rather than for legality.
#include <algorithm>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/SurfaceSphereTree.h"

namespace evograsp {

double SurfaceSphereTree::distanceLowerBound(const Eigen::Isometry3d& X_OM,
                                             const MeshDistanceField& field) const {
  // Branch and bound: a node can hold nothing closer than (its centre's bound − its radius);
  // leaves use the exact distance of their triangles' centroids.
  double best = std::numeric_limits<double>::infinity();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    const double node_bound = field.distanceLowerBound(X_OM * node.center) - node.radius;
    if (node_bound >= best) continue;
    if (node.count > 0) {
      for (int t = node.first; t < node.first + node.count; ++t) {
        const Eigen::Vector3d p0 = X_OM * corners_[static_cast<std::size_t>(3 * t)];
        const Eigen::Vector3d p1 = X_OM * corners_[static_cast<std::size_t>(3 * t + 1)];
        const Eigen::Vector3d p2 = X_OM * corners_[static_cast<std::size_t>(3 * t + 2)];
        const Eigen::Vector3d c = (p0 + p1 + p2) / 3.0;
        const double reach = std::max({(p0 - c).norm(), (p1 - c).norm(), (p2 - c).norm()});
        best = std::min(best, field.distance(c) - reach);
      }
      if (best <= 0) return 0.0;
      continue;
    }
    stack[top++] = -node.count;
    stack[top++] = node.first;
  }
  return std::max(0.0, best);
}

double HandCollisionModel::linkDistanceLowerBound(int link, const Eigen::Isometry3d& X_OL,
                                                  const MeshDistanceField& field) const {
  const LinkData& data = links_[static_cast<std::size_t>(link)];
  const double far = field.distanceLowerBound(X_OL * data.bound.center) - data.bound.radius;
  // Far from the object the cheap bound is enough to take big steps; near it, refine.
  if (far > 10.0) return far;
  return data.tree.distanceLowerBound(X_OL, field);
}

}  // namespace evograsp
