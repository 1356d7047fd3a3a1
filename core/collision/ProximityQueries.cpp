// Distance bounds between hand links and the object, for motion in certified-safe steps (grasp
// execution) rather than for legality.
#include <algorithm>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/SurfaceSphereTree.h"

namespace evograsp {

double SurfaceSphereTree::distanceLowerBound(const Eigen::Isometry3d& X_OM,
                                             const MeshDistanceField& field) const {
  // Branch and bound on the field's O(1) bounds: a node holds nothing closer than its centre's
  // bound minus its radius. Looser than exact leaf distances by up to a grid cell, which only
  // costs a few exact-checked steps at the end of a motion, and far cheaper.
  double best = std::numeric_limits<double>::infinity();
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(stack[--top])];
    const double node_bound = field.distanceLowerBound(X_OM * node.center()) - node.radius;
    if (node_bound >= best) continue;
    if (node.count > 0) {
      best = node_bound;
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
