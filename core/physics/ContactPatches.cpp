#include "core/physics/ContactPatches.h"

#include <algorithm>

#include "core/geometry/RayTriangle.h"
#include "core/geometry/TriangleBins.h"
#include "core/geometry/TriangleSplit.h"

namespace evograsp {

namespace {

// A piece of a triangle, no edge longer than the patch radius, with its face's normal and how
// far its corners move inward.
struct Piece {
  Eigen::Vector3d corners[3];
  Eigen::Vector3d normal;
  double thickness;
  Eigen::Vector3d centroid() const { return (corners[0] + corners[1] + corners[2]) / 3.0; }
};

// Whether some corner of the pieces stands in front of some piece's face by more than `bulge`:
// the surface is concave there, and its hull would bridge the hollow, touching what lies in it
// (a finger through a mug's handle) though the surface itself does not.
bool bulges(const std::vector<Piece>& pieces, std::size_t begin, std::size_t end, double bulge) {
  for (std::size_t i = begin; i < end; ++i)
    for (std::size_t j = begin; j < end; ++j)
      for (const auto& c : pieces[j].corners)
        if (pieces[i].normal.dot(c - pieces[i].corners[0]) > bulge) return true;
  return false;
}

void split(std::vector<Piece>& pieces, std::size_t begin, std::size_t end, double radius,
           double bulge, std::vector<std::vector<Eigen::Vector3d>>& patches) {
  Aabb box;
  for (std::size_t i = begin; i < end; ++i)
    for (const auto& c : pieces[i].corners) box.extend(c);
  if (end - begin == 1 ||
      (0.5 * box.size().norm() <= radius && !bulges(pieces, begin, end, bulge))) {
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = begin; i < end; ++i)
      for (const auto& c : pieces[i].corners) {
        points.push_back(c);
        points.push_back(c - pieces[i].thickness * pieces[i].normal);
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
  split(pieces, begin, middle, radius, bulge, patches);
  split(pieces, middle, end, radius, bulge, patches);
}

// Below this a patch would be too flat for the simulator to take its hull.
constexpr double kMinThicknessMm = 0.05;

// How far material lies behind point p of triangle `own`, along -n, up to `limit`: the distance
// to the next surface the inward ray meets.
double materialBehind(const TriangleBins& bins, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                      int own, double limit) {
  const Eigen::Vector3d end = p - limit * n;
  double nearest = limit;
  bins.forEachNear(p.cwiseMin(end), p.cwiseMax(end), [&](int t) {
    if (t != own) {
      const double hit =
          rayTriangleHit(p, -n, bins.corner(t, 0), bins.corner(t, 1), bins.corner(t, 2));
      if (hit > 1e-9) nearest = std::min(nearest, hit);
    }
    return true;
  });
  return nearest;
}

// The inward move of a piece: the thickness asked for, but no more than half the material behind
// it. A thin wall (a glass's, a flask's) thickened by more than its own width would poke out of
// the far side, where the hand then finds it in contact from the start.
double pieceThickness(const TriangleBins& bins, const Piece& piece, int own, double thickness) {
  const Eigen::Vector3d centre = piece.centroid();
  double behind = materialBehind(bins, centre, piece.normal, own, 2.0 * thickness);
  for (const Eigen::Vector3d& corner : piece.corners)
    behind = std::min(behind, materialBehind(bins, corner + 0.1 * (centre - corner), piece.normal,
                                             own, 2.0 * thickness));
  return std::max(kMinThicknessMm, std::min(thickness, 0.5 * behind));
}

}  // namespace

std::vector<std::vector<Eigen::Vector3d>> contactPatches(const TriangleMesh& mesh, double radius_mm,
                                                         double thickness_mm, double max_bulge_mm) {
  if (mesh.triangleCount() == 0) return {};
  std::vector<Piece> pieces;
  std::vector<Eigen::Vector3d> corners;
  const TriangleBins bins(mesh, std::max(4.0, 2.0 * thickness_mm));
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
    const Eigen::Vector3d a = mesh.corner(t, 0), b = mesh.corner(t, 1), c = mesh.corner(t, 2);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 1e-12)) continue;  // a sliver has no side to thicken toward
    corners.clear();
    appendSplitTriangle(a, b, c, radius_mm, corners);
    for (std::size_t k = 0; k + 2 < corners.size(); k += 3) {
      Piece piece{{corners[k], corners[k + 1], corners[k + 2]}, n.normalized(), thickness_mm};
      piece.thickness = pieceThickness(bins, piece, static_cast<int>(t), thickness_mm);
      pieces.push_back(piece);
    }
  }
  std::vector<std::vector<Eigen::Vector3d>> patches;
  if (!pieces.empty()) split(pieces, 0, pieces.size(), radius_mm, max_bulge_mm, patches);
  return patches;
}

}  // namespace evograsp
