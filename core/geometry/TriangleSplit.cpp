#include "core/geometry/TriangleSplit.h"

#include <algorithm>
#include <limits>

namespace evograsp {

namespace {
void split(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
           double max_edge2, int depth, std::vector<Eigen::Vector3d>& out) {
  const double ab = (b - a).squaredNorm(), bc = (c - b).squaredNorm(), ca = (a - c).squaredNorm();
  const double longest = std::max({ab, bc, ca});
  if (longest <= max_edge2 || depth <= 0) {
    out.insert(out.end(), {a, b, c});
    return;
  }
  if (longest == ab) {
    const Eigen::Vector3d m = 0.5 * (a + b);
    split(a, m, c, max_edge2, depth - 1, out);
    split(m, b, c, max_edge2, depth - 1, out);
  } else if (longest == bc) {
    const Eigen::Vector3d m = 0.5 * (b + c);
    split(a, b, m, max_edge2, depth - 1, out);
    split(a, m, c, max_edge2, depth - 1, out);
  } else {
    const Eigen::Vector3d m = 0.5 * (c + a);
    split(a, b, m, max_edge2, depth - 1, out);
    split(m, b, c, max_edge2, depth - 1, out);
  }
}
}  // namespace

void appendSplitTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                         const Eigen::Vector3d& c, double max_edge_mm,
                         std::vector<Eigen::Vector3d>& out, int max_depth) {
  const double max_edge2 =
      max_edge_mm > 0 ? max_edge_mm * max_edge_mm : std::numeric_limits<double>::infinity();
  split(a, b, c, max_edge2, max_depth, out);
}

}  // namespace evograsp
