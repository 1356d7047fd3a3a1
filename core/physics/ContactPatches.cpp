#include "core/physics/ContactPatches.h"

#include <algorithm>

#include "core/geometry/TriangleSplit.h"

namespace evograsp {

namespace {

// A piece of a triangle, no edge longer than the patch radius, with its face's normal.
struct Piece {
  Eigen::Vector3d corners[3];
  Eigen::Vector3d normal;
  Eigen::Vector3d centroid() const { return (corners[0] + corners[1] + corners[2]) / 3.0; }
};

void split(std::vector<Piece>& pieces, std::size_t begin, std::size_t end, double radius,
           std::vector<std::vector<Eigen::Vector3d>>& patches, double thickness) {
  Aabb box;
  for (std::size_t i = begin; i < end; ++i)
    for (const auto& c : pieces[i].corners) box.extend(c);
  if (end - begin == 1 || 0.5 * box.size().norm() <= radius) {
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = begin; i < end; ++i)
      for (const auto& c : pieces[i].corners) {
        points.push_back(c);
        points.push_back(c - thickness * pieces[i].normal);
      }
    // Shared corners once: each point is work for every support query of the collider.
    std::sort(points.begin(), points.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    points.erase(std::unique(points.begin(), points.end()), points.end());
    patches.push_back(std::move(points));
    return;
  }
  int axis = 0;
  box.size().maxCoeff(&axis);
  const std::size_t middle = begin + (end - begin) / 2;
  std::nth_element(
      pieces.begin() + static_cast<std::ptrdiff_t>(begin),
      pieces.begin() + static_cast<std::ptrdiff_t>(middle),
      pieces.begin() + static_cast<std::ptrdiff_t>(end),
      [axis](const Piece& a, const Piece& b) { return a.centroid()[axis] < b.centroid()[axis]; });
  split(pieces, begin, middle, radius, patches, thickness);
  split(pieces, middle, end, radius, patches, thickness);
}

}  // namespace

std::vector<std::vector<Eigen::Vector3d>> contactPatches(const TriangleMesh& mesh, double radius_mm,
                                                         double thickness_mm) {
  std::vector<Piece> pieces;
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 1e-12)) continue;  // a sliver has no side to thicken toward
    corners.clear();
    appendSplitTriangle(a, b, c, radius_mm, corners);
    for (std::size_t k = 0; k + 2 < corners.size(); k += 3)
      pieces.push_back({{corners[k], corners[k + 1], corners[k + 2]}, n.normalized()});
  }
  std::vector<std::vector<Eigen::Vector3d>> patches;
  if (!pieces.empty()) split(pieces, 0, pieces.size(), radius_mm, patches, thickness_mm);
  return patches;
}

}  // namespace evograsp
