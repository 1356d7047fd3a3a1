#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace evograsp {

// Where the ray p + t·d, t > 0, meets the solid triangle (a, b, c): its t, or infinity when it
// misses or runs parallel to the triangle (Möller–Trumbore). Inline: the inside test and the
// patch builder call it for every triangle near each of many points.
inline double rayTriangleHit(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c) {
  constexpr double kMiss = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return kMiss;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return kMiss;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return kMiss;
  const double t = e2.dot(q) / det;
  return t > 0 ? t : kMiss;
}

}  // namespace evograsp
