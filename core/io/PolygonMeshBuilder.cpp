#include "core/io/PolygonMeshBuilder.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace evograsp::io {

namespace {
// The corner a quad is split from: its reflex corner when it has one (a split from any other
// corner would leave a triangle outside the quad), else corner 0. assimp's rule.
std::size_t quadSplitCorner(const std::vector<Eigen::Vector3d>& positions, const int* q) {
  const auto at = [&](std::size_t k) -> const Eigen::Vector3d& {
    return positions[static_cast<std::size_t>(q[k % 4])];
  };
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d& v = at(i);
    const Eigen::Vector3d left = (at(i + 3) - v).normalized();
    const Eigen::Vector3d diagonal = (at(i + 2) - v).normalized();
    const Eigen::Vector3d right = (at(i + 1) - v).normalized();
    const double angle = std::acos(std::clamp(left.dot(diagonal), -1.0, 1.0)) +
                         std::acos(std::clamp(right.dot(diagonal), -1.0, 1.0));
    if (angle > M_PI) return i;
  }
  return 0;
}
}  // namespace

PolygonMeshBuilder::PolygonMeshBuilder(std::vector<Eigen::Vector3d> positions)
    : positions_(std::move(positions)), used_(positions_.size(), false) {}

void PolygonMeshBuilder::addPolygon(const int* corners, std::size_t count) {
  if (count < 3) return;
  for (std::size_t k = 0; k < count; ++k) used_[static_cast<std::size_t>(corners[k])] = true;
  const std::size_t start = count == 4 ? quadSplitCorner(positions_, corners) : 0;
  const auto corner = [&](std::size_t k) { return corners[(start + k) % count]; };
  for (std::size_t k = 1; k + 1 < count; ++k)
    triangles_.emplace_back(corner(0), corner(k), corner(k + 1));
}

TriangleMesh PolygonMeshBuilder::take() {
  TriangleMesh mesh;
  std::vector<int> renumbered(positions_.size(), -1);
  std::map<std::tuple<double, double, double>, int> ids;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (!used_[i]) continue;
    const Eigen::Vector3d& p = positions_[i];
    const auto [it, inserted] =
        ids.emplace(std::make_tuple(p.x(), p.y(), p.z()), static_cast<int>(mesh.vertices.size()));
    if (inserted) mesh.vertices.push_back(p);
    renumbered[i] = it->second;
  }
  for (const Eigen::Vector3i& t : triangles_) {
    const Eigen::Vector3i r(renumbered[static_cast<std::size_t>(t[0])],
                            renumbered[static_cast<std::size_t>(t[1])],
                            renumbered[static_cast<std::size_t>(t[2])]);
    if (r[0] == r[1] || r[1] == r[2] || r[0] == r[2]) continue;  // collapsed: no surface
    mesh.triangles.push_back(r);
  }
  return mesh;
}

}  // namespace evograsp::io
