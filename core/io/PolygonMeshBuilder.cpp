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

// Polygons up to this many corners are split by ear clipping (O(n^3) at worst), larger ones as
// a fan, so that a hostile file of huge faces cannot make the split take minutes.
constexpr std::size_t kMaxEarClippedCorners = 64;

// Ear clipping in the polygon's own plane (projected along its Newell normal): the triangles
// stay inside a concave polygon, as assimp's split kept them. Appends corner positions (0 to
// count-1) to `out`; false when the polygon is too degenerate or tangled to clip, and the
// caller then fans it.
bool clipEars(const std::vector<Eigen::Vector3d>& positions, const int* corners, std::size_t count,
              std::vector<std::size_t>& out) {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& a = positions[static_cast<std::size_t>(corners[k])];
    const Eigen::Vector3d& b = positions[static_cast<std::size_t>(corners[(k + 1) % count])];
    normal += a.cross(b);
  }
  Eigen::Index axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  if (!(std::abs(normal[axis]) > 0)) return false;
  const Eigen::Index u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double sign = normal[axis] > 0 ? 1.0 : -1.0;  // counter-clockwise in (u, v)
  std::vector<Eigen::Vector2d> p(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& q = positions[static_cast<std::size_t>(corners[k])];
    p[k] = Eigen::Vector2d(q[u], sign * q[v]);
  }
  const auto cross = [&](std::size_t a, std::size_t b, std::size_t c) {
    return (p[b] - p[a]).x() * (p[c] - p[a]).y() - (p[b] - p[a]).y() * (p[c] - p[a]).x();
  };
  std::vector<std::size_t> left(count);
  for (std::size_t k = 0; k < count; ++k) left[k] = k;
  while (left.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < left.size() && !clipped; ++i) {
      const std::size_t a = left[(i + left.size() - 1) % left.size()], b = left[i],
                        c = left[(i + 1) % left.size()];
      if (cross(a, b, c) <= 0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (const std::size_t q : left)
        if (q != a && q != b && q != c && cross(a, b, q) >= 0 && cross(b, c, q) >= 0 &&
            cross(c, a, q) >= 0)
          empty = false;
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return false;
  }
  out.insert(out.end(), {left[0], left[1], left[2]});
  return true;
}
}  // namespace

PolygonMeshBuilder::PolygonMeshBuilder(std::vector<Eigen::Vector3d> positions)
    : positions_(std::move(positions)), used_(positions_.size(), false) {}

void PolygonMeshBuilder::addPolygon(const int* corners, std::size_t count) {
  if (count < 3) return;
  for (std::size_t k = 0; k < count; ++k) used_[static_cast<std::size_t>(corners[k])] = true;
  if (count > 4 && count <= kMaxEarClippedCorners) {
    ears_.clear();
    if (clipEars(positions_, corners, count, ears_)) {
      for (std::size_t k = 0; k + 2 < ears_.size(); k += 3)
        triangles_.emplace_back(corners[ears_[k]], corners[ears_[k + 1]], corners[ears_[k + 2]]);
      return;
    }
  }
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
