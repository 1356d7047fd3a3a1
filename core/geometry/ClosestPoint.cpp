#include "core/geometry/ClosestPoint.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Errors.h"

namespace evograsp {

namespace {

// Below this sin² of the angle at a, Ericson's barycentrics lose all precision (their relative
// error grows like eps / sin²), so such slivers take the slower but well-conditioned path.
constexpr double kSliverSin2 = 1e-12;

Eigen::Vector3d closestPointOnSliver(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                     const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double n2 = n.squaredNorm();
  if (n2 > 0.0) {
    const Eigen::Vector3d q = p - n * (n.dot(p - a) / n2);
    // Inside tests against n itself stay meaningful however thin the triangle is; a wrong
    // verdict right at an edge costs nothing because the edge answer is then just as close.
    if ((b - a).cross(q - a).dot(n) >= 0.0 && (c - b).cross(q - b).dot(n) >= 0.0 &&
        (a - c).cross(q - c).dot(n) >= 0.0)
      return q;
  }
  Eigen::Vector3d best = closestPointOnSegment(p, a, b);
  double best2 = (p - best).squaredNorm();
  for (const Eigen::Vector3d& q :
       {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)}) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best = q;
    }
  }
  return best;
}

}  // namespace

Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  // |ab × ac|² = |ab|²|ac|² sin²(A); the test also catches repeated corners (both sides zero).
  if (!(ab.cross(ac).squaredNorm() > kSliverSin2 * ab.squaredNorm() * ac.squaredNorm()))
    return closestPointOnSliver(p, a, b, c);

  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double den = d1 - d3;
    return den > 0.0 ? Eigen::Vector3d(a + (d1 / den) * ab) : a;
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double den = d2 - d6;
    return den > 0.0 ? Eigen::Vector3d(a + (d2 / den) * ac) : a;
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double num = d4 - d3;
    const double den = num + (d5 - d6);
    return den > 0.0 ? Eigen::Vector3d(b + (num / den) * (c - b)) : b;
  }

  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closestPointOnSliver(p, a, b, c);
  const double v = vb / sum;
  const double w = vc / sum;
  return a + v * ab + w * ac;
}

ClosestPointResult closestPointBruteForce(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  if (mesh.empty()) throw InvalidArgument("closestPointBruteForce: the mesh has no triangles");
  ClosestPointResult best{Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity(), -1};
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
    const double d2 = (p - q).squaredNorm();
    if (d2 < best2 || best.triangle < 0) {
      best2 = d2;
      best.point = q;
      best.triangle = static_cast<int>(t);
    }
  }
  best.distance = std::sqrt(best2);
  return best;
}

}  // namespace evograsp
