#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/geometry/TriangleMesh.h"

namespace evograsp {

class ByteReader;
class ByteWriter;

// A uniform grid over a mesh's bounds where each cell lists the triangles whose bounding box
// overlaps it. Answers "which triangles can meet this small box" with a few array reads, which
// the exact link-versus-object test needs many times per evaluation near contact.
//
// Each cell also carries planar slabs: a plane n.x = o and half-thickness h such that the part of
// the mesh inside the (closed) cell lies within |n.x - o| <= h. One slab bounds the whole cell;
// the cell's triangles are further grouped by plane, each group with its own slab. A convex set
// (a triangle, a sphere) that lies strictly on one side of a slab cannot meet the mesh in that
// cell, which settles most near-flush contacts without any triangle-triangle test.
// Immutable after construction; queries only read.
class TriangleBins {
 public:
  explicit TriangleBins(const TriangleMesh& mesh, double cell_mm = 2.0);

  // The byte image for the build cache, and back. fromBytes checks every size and index against
  // the image and throws CacheFormatError on a mismatch, so a damaged image never yields bins
  // that read out of bounds. writeBytes(fromBytes(image)) == image.
  void writeBytes(ByteWriter& out) const;
  static TriangleBins fromBytes(ByteReader& in);

  // Calls visit(t) for each triangle whose bounding box may overlap [lo, hi]; a triangle can be
  // visited more than once. Returns false early when visit returns false.
  template <typename Visit>
  bool forEachNear(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Visit&& visit) const {
    Eigen::Vector3i a, b;
    if (!cellRange(lo, hi, a, b)) return true;
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          const Cell& cell = cells_[index(x, y, z)];
          if (cell.count == 0) continue;
          const std::uint32_t first = groups_[cell.first_group].first;
          for (std::uint32_t i = first; i < first + cell.count; ++i)
            if (!visit(static_cast<int>(triangles_[i]))) return false;
        }
    return true;
  }

  // Calls visit(t) for each triangle that may meet the triangle (p0, p1, p2), skipping those a
  // slab proves apart in a cell. A triangle can be visited more than once. Returns false early
  // when visit returns false.
  template <typename Visit>
  bool forEachTouchable(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2, double slack, Visit&& visit) const {
    const Eigen::Vector3d lo = p0.cwiseMin(p1).cwiseMin(p2).array() - slack;
    const Eigen::Vector3d hi = p0.cwiseMax(p1).cwiseMax(p2).array() + slack;
    Eigen::Vector3i a, b;
    if (!cellRange(lo, hi, a, b)) return true;
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          const Cell& cell = cells_[index(x, y, z)];
          if (cell.count == 0 || cell.slab.separates(p0, p1, p2)) continue;
          for (std::uint32_t g = cell.first_group; g < cell.first_group + cell.groups; ++g) {
            const Group& group = groups_[g];
            if (group.slab.separates(p0, p1, p2)) continue;
            for (std::uint32_t i = group.first; i < group.first + group.count; ++i)
              if (!visit(static_cast<int>(triangles_[i]))) return false;
          }
        }
    return true;
  }

  // True when the box c + axes * s, |s_i| <= half_i (axes orthonormal) cannot meet the mesh:
  // each cell it overlaps is empty or has the box strictly on one side of its slab. Gives up
  // (false) when the box spans more than `max_cells` cells. A flat box lying along the
  // surface passes at any gap larger than the two thicknesses, which a ball of the same extent
  // never would.
  bool boxClear(const Eigen::Vector3d& c, const Eigen::Matrix3d& axes, const Eigen::Vector3d& half,
                int max_cells) const {
    return boxClear(c, Eigen::Matrix3d(axes * half.asDiagonal()), max_cells);
  }
  // The same box given by its half-edge vectors, the columns of `edges` (axes_i * half_i):
  // callers that pose many boxes keep them in this form, which saves a product per query.
  bool boxClear(const Eigen::Vector3d& c, const Eigen::Matrix3d& edges, int max_cells) const {
    const Eigen::Vector3d reach = edges.cwiseAbs().rowwise().sum();
    Eigen::Vector3i a, b;
    if (!cellRange(c - reach, c + reach, a, b)) return true;
    if ((b - a + Eigen::Vector3i::Ones()).prod() > max_cells) return false;
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) {
          const Cell& cell = cells_[index(x, y, z)];
          if (cell.count == 0) continue;
          if (cell.slab.h < 0) return false;
          const double r = (edges.transpose() * cell.slab.normal()).cwiseAbs().sum();
          if (!(std::abs(cell.slab.side(c)) > static_cast<double>(cell.slab.h) + r)) return false;
        }
    return true;
  }

  // True when no cell overlapping [lo, hi] holds a triangle: nothing of the mesh is there.
  bool emptyAround(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const;

  const Eigen::Vector3d& corner(int triangle, int k) const {
    return corners_[3 * static_cast<std::size_t>(triangle) + static_cast<std::size_t>(k)];
  }
  // isNearlyDegenerate of the triangle, for the exact tests.
  bool degenerate(int triangle) const {
    return degenerate_[static_cast<std::size_t>(triangle)] != 0;
  }
  std::size_t triangleCount() const { return corners_.size() / 3; }
  std::size_t memoryBytes() const;
  double cellMm() const { return cell_; }

 private:
  TriangleBins() = default;  // for fromBytes
  struct Slab {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    double o = 0;
    double h = -1;  // negative: no usable slab
    double side(const Eigen::Vector3d& p) const { return n.dot(p) - o; }
    // Strictly beyond h on one side: touching the slab does not separate.
    bool separates(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                   const Eigen::Vector3d& p2) const {
      if (h < 0) return false;
      const double s0 = side(p0), s1 = side(p1), s2 = side(p2);
      return (s0 > h && s1 > h && s2 > h) || (s0 < -h && s1 < -h && s2 < -h);
    }
  };
  struct Group {
    Slab slab;
    std::uint32_t first = 0, count = 0;  // into triangles_
  };
  // A cell's slab in float, so that a cell takes half a cache line: the tree walk near the
  // surface reads up to 27 cells per node and waits for each line. Its h is refitted to the
  // float normal and offset at build, so it bounds the cell's pieces exactly as read back.
  struct CellSlab {
    float n[3] = {0, 0, 0};
    float o = 0;
    float h = -1;  // negative: no usable slab
    Eigen::Vector3d normal() const {
      return Eigen::Vector3d(static_cast<double>(n[0]), static_cast<double>(n[1]),
                             static_cast<double>(n[2]));
    }
    double side(const Eigen::Vector3d& p) const {
      return static_cast<double>(n[0]) * p.x() + static_cast<double>(n[1]) * p.y() +
             static_cast<double>(n[2]) * p.z() - static_cast<double>(o);
    }
    bool separates(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                   const Eigen::Vector3d& p2) const {
      if (h < 0) return false;
      const double hd = static_cast<double>(h);
      const double s0 = side(p0), s1 = side(p1), s2 = side(p2);
      return (s0 > hd && s1 > hd && s2 > hd) || (s0 < -hd && s1 < -hd && s2 < -hd);
    }
  };
  // The cell's triangles are those of its groups, stored one group after the other.
  struct Cell {
    CellSlab slab;
    std::uint32_t count = 0;                    // triangles, from groups_[first_group].first
    std::uint32_t first_group = 0, groups = 0;  // into groups_
  };

  // Inline and division-free: the collision test asks for a range at every tree node it visits.
  // The mapping x -> (x - origin) * inv_cell is monotonic, so a triangle box and a query box
  // that overlap still share a cell; the slabs' clip margin dwarfs its rounding.
  bool cellRange(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, Eigen::Vector3i& a,
                 Eigen::Vector3i& b) const {
    for (int k = 0; k < 3; ++k) {
      const double fa = (lo[k] - origin_[k]) * inv_cell_;
      const double fb = (hi[k] - origin_[k]) * inv_cell_;
      // NaN fails both comparisons; afterwards fa <= dims and fb >= 0, so the casts are in range.
      if (!(fb >= 0.0) || !(fa <= dims_[k])) return false;
      // A box touching a cell face counts for both cells: touching must not be missed.
      int ia = 0;
      if (fa > 0.0) {
        ia = static_cast<int>(fa);
        if (static_cast<double>(ia) == fa) --ia;
      }
      a[k] = std::min(ia, dims_[k] - 1);
      b[k] = fb >= dims_[k] - 1 ? dims_[k] - 1 : static_cast<int>(fb);
    }
    return true;
  }
  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(dims_.x()) *
               (static_cast<std::size_t>(y) +
                static_cast<std::size_t>(dims_.y()) * static_cast<std::size_t>(z));
  }
  void buildSlabs(const std::vector<std::uint32_t>& first_of,
                  const std::vector<std::uint32_t>& count_of);

  Eigen::Vector3d origin_;
  double cell_ = 0;
  double inv_cell_ = 0;
  Eigen::Vector3i dims_;
  std::vector<Cell> cells_;
  std::vector<Group> groups_;
  std::vector<std::uint32_t> triangles_;
  std::vector<Eigen::Vector3d> corners_;
  std::vector<char> degenerate_;  // per triangle
};

}  // namespace evograsp
