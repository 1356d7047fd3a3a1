#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

// A uniform grid over a mesh's bounds where each cell lists the triangles whose bounding box
// overlaps it. Answers "which triangles can meet this small box" with a few array reads, which
// the exact link-versus-object test needs many times per evaluation near contact.
class TriangleBins {
 public:
  explicit TriangleBins(const TriangleMesh& mesh, double cell_mm = 2.0);

  // Calls visit(t) for each triangle whose bounding box may overlap [lo, hi]; a triangle can be
  // visited more than once. Returns false early when visit returns false.
  template <typename Visit>
  bool forEachNear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const {
    Eigen::Vector3i a, b;
    if (!cellRange(lo, hi, a, b)) return true;
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          const std::size_t cell = index(x, y, z);
          for (std::uint32_t i = offsets_[cell]; i < offsets_[cell + 1]; ++i)
            if (!visit(static_cast<int>(triangles_[i]))) return false;
        }
    return true;
  }

  // True when no cell overlapping [lo, hi] holds a triangle: nothing of the mesh is there.
  bool emptyAround(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;

  const Eigen::Vector3d& corner(int triangle, int k) const {
    return corners_[3 * static_cast<std::size_t>(triangle) + static_cast<std::size_t>(k)];
  }
  std::size_t triangleCount() const { return corners_.size() / 3; }
  std::size_t memoryBytes() const;

 private:
  bool cellRange(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Eigen::Vector3i& a,
                 Eigen::Vector3i& b) const;
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(dims_.x()) *
               (static_cast<std::size_t>(y) +
                static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(z));
  }

  Eigen::Vector3d origin_;
  double cell_;
  Eigen::Vector3i dims_;
  std::vector<std::uint32_t> offsets_;
  std::vector<std::uint32_t> triangles_;
  std::vector<Eigen::Vector3d> corners_;
};

}  // namespace evograsp
