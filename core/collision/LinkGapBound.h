#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/MeshDistanceField.h"
#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// A tree of bounding spheres over one link's surface that bounds the link's gap to the object
// with the field's exact point distances. The collision model's own bound reads only the field's
// O(1) cell bounds, which beyond the fine grid are tens of millimetres loose: a finger 20 mm
// from the object then looks as if it touched and closing crawls in exact steps. Exact queries
// cost more, so they are made only for the spheres that the cheap bound cannot settle.
class LinkGapBound {
 public:
  // Triangles longer than `max_edge_mm` are split for the tree so that leaf spheres stay small.
  explicit LinkGapBound(const TriangleMesh& mesh, double max_edge_mm = 6.0);

  // A lower bound of the distance between the link posed by X_OL and the field's surface, in
  // [0, enough]: the search stops refining once the gap is proven to be at least `enough`.
  double lowerBound(const Eigen::Isometry3d& X_OL, const MeshDistanceField& field,
                    double enough) const;

 private:
  struct Node {
    Eigen::Vector3d center;
    double radius;
    int left = -1, right = -1;  // both -1 for a leaf
  };
  int build(std::vector<Eigen::Vector3d>& corners, int begin, int end);

  std::vector<Node> nodes_;
};

}  // namespace evograsp
