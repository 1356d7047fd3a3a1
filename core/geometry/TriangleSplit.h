#pragma once

#include <Eigen/Core>
#include <vector>

namespace evograsp {

// Appends the corners of triangle (a, b, c) split at the midpoint of its longest edge, again and
// again, until no edge is longer than `max_edge_mm` (or `max_depth` halvings were made): small
// pieces give bounding volumes that hug the surface.
void appendSplitTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double max_edge_mm,
                         std::vector<Eigen::Vector3d>& out, int max_depth = 24);

}  // namespace evograsp
