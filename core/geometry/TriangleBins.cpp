#include "core/geometry/TriangleBins.h"

#include <algorithm>
#include <cmath>

#include "core/Errors.h"

namespace evograsp {

namespace {

// The cell is clipped with this much room on every side, and slabs are this much thicker than
// the clipped geometry: rounding in the clipping (~1e-13 mm here) must never shave off a point
// of the mesh that lies in the closed cell.
constexpr double kClipMarginMm = 1e-7;
constexpr double kSlabSlackMm = 1e-7;
// Triangles join a plane group when they are this close to coplanar; a looser grouping only
// makes the group's slab thicker, never wrong.
constexpr double kGroupCosine = 1.0 - 1e-6;
constexpr double kGroupDistanceMm = 1e-4;

// Up to 3 + 6 vertices: each of the six clipping planes adds at most one.
struct Polygon {
  Eigen::Vector3d v[12];
  int n = 0;
};

// Sutherland-Hodgman against the box [lo, hi], one axis-aligned plane at a time.
void clipToBox(Polygon& poly, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  for (int axis = 0; axis < 3 && poly.n > 0; ++axis)
    for (int upper = 0; upper < 2 && poly.n > 0; ++upper) {
      const double bound = upper ? hi[axis] : lo[axis];
      const auto inside = [&](const Eigen::Vector3d& p) {
        return upper ? p[axis] <= bound : p[axis] >= bound;
      };
      Polygon out;
      for (int i = 0; i < poly.n; ++i) {
        const Eigen::Vector3d& a = poly.v[i];
        const Eigen::Vector3d& b = poly.v[(i + 1) % poly.n];
        const bool ia = inside(a), ib = inside(b);
        if (ia) out.v[out.n++] = a;
        if (ia != ib) {
          const double t = (bound - a[axis]) / (b[axis] - a[axis]);
          Eigen::Vector3d x = a + t * (b - a);
          x[axis] = bound;
          out.v[out.n++] = x;
        }
      }
      poly = out;
    }
}

}  // namespace

TriangleBins::TriangleBins(const TriangleMesh& mesh, double cell_mm) {
  if (mesh.empty()) throw InvalidArgument("TriangleBins: empty mesh");
  if (!(cell_mm > 0)) throw InvalidArgument("TriangleBins: cell size must be positive");
  const Aabb box = boundingBox(mesh);
  const Eigen::Vector3d size = box.size();
  // Keep the grid within a few million cells whatever the object's size.
  cell_ = std::max(cell_mm, std::cbrt(size.prod() / 4e6));
  inv_cell_ = 1.0 / cell_;
  origin_ = box.min - Eigen::Vector3d::Constant(0.5 * cell_);
  dims_ = ((size.array() + cell_) / cell_).ceil().cast<int>().max(1);
  const std::size_t cells = static_cast<std::size_t>(dims_.x()) * dims_.y() * dims_.z();

  corners_.reserve(3 * mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    for (int k = 0; k < 3; ++k) corners_.push_back(mesh.corner(t, k));

  std::vector<std::uint32_t> counts(cells + 1, 0);
  const auto forCells = [&](std::size_t t, auto&& f) {
    Aabb tb;
    for (int k = 0; k < 3; ++k) tb.extend(corners_[3 * t + static_cast<std::size_t>(k)]);
    Eigen::Vector3i a, b;
    if (!cellRange(tb.min, tb.max, a, b)) return;
    for (int z = a.z(); z <= b.z(); ++z)
      for (int y = a.y(); y <= b.y(); ++y)
        for (int x = a.x(); x <= b.x(); ++x) f(index(x, y, z));
  };
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    forCells(t, [&](std::size_t c) { ++counts[c + 1]; });
  cells_.assign(cells, Cell{});
  // Per cell, where its triangles start and how many it has before the slabs sort them.
  std::vector<std::uint32_t> first(cells), count(cells, 0);
  std::uint32_t total = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    first[c] = total;
    total += counts[c + 1];
  }
  triangles_.resize(total);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    forCells(t, [&](std::size_t c) {
      triangles_[first[c] + count[c]++] = static_cast<std::uint32_t>(t);
    });
  buildSlabs(first, count);
  degenerate_.resize(mesh.triangleCount());
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    degenerate_[t] = isNearlyDegenerate(corners_[3 * t], corners_[3 * t + 1], corners_[3 * t + 2]);
}

void TriangleBins::buildSlabs(const std::vector<std::uint32_t>& first_of,
                              const std::vector<std::uint32_t>& count_of) {
  std::vector<std::uint32_t> kept;
  kept.reserve(triangles_.size());
  struct Piece {
    std::uint32_t triangle;
    Polygon poly;
    Eigen::Vector3d normal;  // unit, zero for a degenerate triangle
    double area;
    int group;
  };
  std::vector<Piece> pieces;
  struct Building {
    Slab slab;
    std::vector<int> members;
  };
  std::vector<Building> building;

  const auto fitSlab = [](Slab& slab, const Eigen::Vector3d& n, const std::vector<Piece>& all,
                          const std::vector<int>& members) {
    double lo = INFINITY, hi = -INFINITY;
    for (const int m : members) {
      const Piece& p = all[static_cast<std::size_t>(m)];
      for (int i = 0; i < p.poly.n; ++i) {
        const double s = n.dot(p.poly.v[i]);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    }
    slab.n = n;
    slab.o = 0.5 * (lo + hi);
    slab.h = 0.5 * (hi - lo) + kSlabSlackMm + 1e-15 * std::max(std::abs(lo), std::abs(hi));
  };

  // The same fit for the float normal and offset a cell stores, with h rounded up.
  const auto floatSlab = [&fitSlab](const Eigen::Vector3d& n, const std::vector<Piece>& all,
                                    const std::vector<int>& members) {
    Slab fitted;
    fitSlab(fitted, n.cast<float>().cast<double>(), all, members);
    CellSlab slab;
    for (int k = 0; k < 3; ++k) slab.n[k] = static_cast<float>(fitted.n[k]);
    slab.o = static_cast<float>(fitted.o);
    double h = 0;
    for (const int m : members) {
      const Piece& p = all[static_cast<std::size_t>(m)];
      for (int i = 0; i < p.poly.n; ++i) h = std::max(h, std::abs(slab.side(p.poly.v[i])));
    }
    h += kSlabSlackMm + 1e-15 * std::abs(fitted.o) + 1e-15 * h;
    slab.h = static_cast<float>(h);
    if (static_cast<double>(slab.h) < h) slab.h = std::nextafter(slab.h, INFINITY);
    return slab;
  };

  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y)
      for (int x = 0; x < dims_.x(); ++x) {
        const std::size_t at = index(x, y, z);
        Cell& cell = cells_[at];
        const Eigen::Vector3d lo =
            origin_ + Eigen::Vector3d(x, y, z) * cell_ - Eigen::Vector3d::Constant(kClipMarginMm);
        const Eigen::Vector3d hi = origin_ + Eigen::Vector3d(x + 1, y + 1, z + 1) * cell_ +
                                   Eigen::Vector3d::Constant(kClipMarginMm);
        pieces.clear();
        for (std::uint32_t i = first_of[at]; i < first_of[at] + count_of[at]; ++i) {
          Piece p;
          p.triangle = triangles_[i];
          for (int k = 0; k < 3; ++k) p.poly.v[k] = corner(static_cast<int>(p.triangle), k);
          p.poly.n = 3;
          const Eigen::Vector3d cross =
              (p.poly.v[1] - p.poly.v[0]).cross(p.poly.v[2] - p.poly.v[0]);
          clipToBox(p.poly, lo, hi);
          // A triangle whose box overlaps the cell but whose surface misses it has nothing to
          // meet there.
          if (p.poly.n == 0) continue;
          const double norm = cross.norm();
          const double scale = (p.poly.v[0] - p.poly.v[1]).squaredNorm() + 1.0;
          p.normal = norm > 1e-12 * scale ? Eigen::Vector3d(cross / norm) : Eigen::Vector3d::Zero();
          p.area = norm;
          p.group = -1;
          pieces.push_back(p);
        }
        const auto first = static_cast<std::uint32_t>(kept.size());
        cell = Cell{CellSlab{}, 0, static_cast<std::uint32_t>(groups_.size()), 0};
        if (pieces.empty()) continue;

        // Whole-cell slab: the area-weighted mean normal, or the largest piece's when sheets
        // facing opposite ways cancel out.
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double area = 0;
        const Piece* largest = &pieces.front();
        for (const Piece& p : pieces) {
          sum += p.area * p.normal;
          area += p.area;
          if (p.area > largest->area) largest = &p;
        }
        std::vector<int> all(pieces.size());
        for (std::size_t i = 0; i < pieces.size(); ++i) all[i] = static_cast<int>(i);
        const Eigen::Vector3d n =
            sum.norm() > 0.5 * area ? Eigen::Vector3d(sum.normalized()) : largest->normal;
        if (n.squaredNorm() > 0.5) cell.slab = floatSlab(n, pieces, all);

        building.clear();
        for (std::size_t i = 0; i < pieces.size(); ++i) {
          Piece& p = pieces[i];
          if (p.normal.squaredNorm() > 0.5) {
            for (std::size_t g = 0; g < building.size() && p.group < 0; ++g) {
              const Slab& s = building[g].slab;
              if (s.h < 0 || std::abs(s.n.dot(p.normal)) < kGroupCosine) continue;
              bool close = true;
              for (int k = 0; k < p.poly.n && close; ++k)
                close = std::abs(s.side(p.poly.v[k])) <= kGroupDistanceMm;
              if (close) p.group = static_cast<int>(g);
            }
          }
          if (p.group < 0) {
            Building b;
            if (p.normal.squaredNorm() > 0.5) {
              b.slab.n = p.normal;
              b.slab.o = p.normal.dot(p.poly.v[0]);
              b.slab.h = 0;
            }
            p.group = static_cast<int>(building.size());
            building.push_back(b);
          }
          building[static_cast<std::size_t>(p.group)].members.push_back(static_cast<int>(i));
        }
        for (Building& b : building) {
          Group group;
          if (b.slab.h >= 0) fitSlab(group.slab, b.slab.n, pieces, b.members);
          group.first = static_cast<std::uint32_t>(kept.size());
          group.count = static_cast<std::uint32_t>(b.members.size());
          for (const int m : b.members)
            kept.push_back(pieces[static_cast<std::size_t>(m)].triangle);
          groups_.push_back(group);
        }
        cell.count = static_cast<std::uint32_t>(kept.size()) - first;
        cell.groups = static_cast<std::uint32_t>(building.size());
      }
  triangles_.swap(kept);
  triangles_.shrink_to_fit();
  groups_.shrink_to_fit();
}

bool TriangleBins::emptyAround(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  Eigen::Vector3i a, b;
  if (!cellRange(lo, hi, a, b)) return true;
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x)
        if (cells_[index(x, y, z)].count > 0) return false;
  return true;
}

std::size_t TriangleBins::memoryBytes() const {
  return cells_.capacity() * sizeof(Cell) + groups_.capacity() * sizeof(Group) +
         triangles_.capacity() * sizeof(std::uint32_t) +
         corners_.capacity() * sizeof(Eigen::Vector3d) + degenerate_.capacity();
}

}  // namespace evograsp
