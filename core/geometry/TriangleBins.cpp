#include "core/geometry/TriangleBins.h"

#include <algorithm>
#include <cmath>

#include "core/Errors.h"

namespace evograsp {

TriangleBins::TriangleBins(const TriangleMesh& mesh, double cell_mm) {
  if (mesh.empty()) throw InvalidArgument("TriangleBins: empty mesh");
  if (!(cell_mm > 0)) throw InvalidArgument("TriangleBins: cell size must be positive");
  const Aabb box = boundingBox(mesh);
  const Eigen::Vector3d size = box.size();
  // Keep the grid within a few million cells whatever the object's size.
  cell_ = std::max(cell_mm, std::cbrt(size.prod() / 4e6));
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
  offsets_.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) offsets_[c + 1] = offsets_[c] + counts[c + 1];
  triangles_.resize(offsets_[cells]);
  std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    forCells(t, [&](std::size_t c) { triangles_[fill[c]++] = static_cast<std::uint32_t>(t); });
}

bool TriangleBins::cellRange(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                             Eigen::Vector3i& a, Eigen::Vector3i& b) const {
  const Eigen::Vector3d fa = (lo - origin_) / cell_;
  const Eigen::Vector3d fb = (hi - origin_) / cell_;
  for (int k = 0; k < 3; ++k) {
    // A box touching a cell face counts for both cells: touching must not be missed.
    if (!(fb[k] >= 0.0) || !(fa[k] <= dims_[k])) return false;
    a[k] = std::max(0, static_cast<int>(std::floor(fa[k])) - (fa[k] == std::floor(fa[k]) ? 1 : 0));
    b[k] = std::min(dims_[k] - 1, static_cast<int>(std::floor(fb[k])));
    a[k] = std::min(a[k], dims_[k] - 1);
  }
  return true;
}

bool TriangleBins::emptyAround(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) const {
  Eigen::Vector3i a, b;
  if (!cellRange(lo, hi, a, b)) return true;
  for (int z = a.z(); z <= b.z(); ++z)
    for (int y = a.y(); y <= b.y(); ++y)
      for (int x = a.x(); x <= b.x(); ++x) {
        const std::size_t cell = index(x, y, z);
        if (offsets_[cell + 1] > offsets_[cell]) return false;
      }
  return true;
}

std::size_t TriangleBins::memoryBytes() const {
  return offsets_.size() * sizeof(std::uint32_t) + triangles_.size() * sizeof(std::uint32_t) +
         corners_.size() * sizeof(Eigen::Vector3d);
}

}  // namespace evograsp
