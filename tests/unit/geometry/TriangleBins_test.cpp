// The slab certificates of TriangleBins against brute force: whatever they skip must be a
// triangle pair (or box and triangle) that does not meet.
#include "core/geometry/TriangleBins.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "core/collision/MeshCollision.h"

namespace evograsp {
namespace {

using Eigen::Vector3d;

// A faceted cylinder wall with a thin inner wall 1 mm inside it: curved sheets, creases and
// cells holding two sheets, as in a drinking glass.
TriangleMesh makeTube(double radius, double height, int segments) {
  TriangleMesh mesh;
  for (const double r : {radius, radius - 1.0})
    for (int i = 0; i < segments; ++i) {
      const double a = 2.0 * M_PI * i / segments;
      mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
      mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), height);
    }
  for (int wall = 0; wall < 2; ++wall)
    for (int i = 0; i < segments; ++i) {
      const int o = 2 * segments * wall;
      const int a = o + 2 * i, b = o + 2 * ((i + 1) % segments);
      mesh.triangles.emplace_back(a, b, b + 1);
      mesh.triangles.emplace_back(a, b + 1, a + 1);
    }
  return mesh;
}

bool bruteForceTouches(const TriangleMesh& mesh, const Vector3d& p0, const Vector3d& p1,
                       const Vector3d& p2) {
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    if (trianglesIntersect(p0, p1, p2, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2)))
      return true;
  return false;
}

TEST(TriangleBins, SlabsNeverSkipATouchingTriangle) {
  const TriangleMesh mesh = makeTube(20.0, 30.0, 40);
  const TriangleBins bins(mesh, 2.0);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t touching = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    // Small triangles around the outer wall, most nearly tangent to it, within +-0.3 mm.
    const double a = M_PI * u(rng), z = 15.0 + 12.0 * u(rng);
    const Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Vector3d tangent(-std::sin(a), std::cos(a), 0.0);
    const Vector3d centre = (20.0 + 0.3 * u(rng)) * radial + Vector3d(0, 0, z);
    const double size = 0.5 + 3.0 * std::abs(u(rng));
    const double tilt = trial % 4 == 0 ? 1.0 : 0.05;
    Vector3d p[3];
    for (auto& q : p)
      q = centre + size * (u(rng) * tangent + u(rng) * Vector3d::UnitZ() + tilt * u(rng) * radial);
    const bool expected = bruteForceTouches(mesh, p[0], p[1], p[2]);
    bool found = false;
    bins.forEachTouchable(p[0], p[1], p[2], 1e-7, [&](int t) {
      found = trianglesIntersect(p[0], p[1], p[2], bins.corner(t, 0), bins.corner(t, 1),
                                 bins.corner(t, 2));
      return !found;
    });
    ASSERT_EQ(found, expected) << "trial " << trial;
    touching += expected;
  }
  EXPECT_GT(touching, 1000u);
}

TEST(TriangleBins, ClearBoxesMeetNoTriangle) {
  const TriangleMesh mesh = makeTube(20.0, 30.0, 40);
  const TriangleBins bins(mesh, 2.0);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t clear = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const double a = M_PI * u(rng), z = 15.0 + 12.0 * u(rng);
    const Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Vector3d centre = (20.2 + 0.3 * u(rng)) * radial + Vector3d(0, 0, z);
    const Eigen::Matrix3d axes =
        Eigen::AngleAxisd(0.1 * u(rng), Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix() *
        (Eigen::Matrix3d() << radial, Vector3d(-radial.y(), radial.x(), 0), Vector3d::UnitZ())
            .finished();
    const Vector3d half(0.05 + 0.1 * std::abs(u(rng)), 0.5 + 2.0 * std::abs(u(rng)),
                        0.5 + 2.0 * std::abs(u(rng)));
    if (!bins.boxClear(centre, axes, half, 64)) continue;
    ++clear;
    // A triangle meets the solid box iff it crosses a face or has a corner inside.
    Vector3d corner[8];
    for (int k = 0; k < 8; ++k)
      corner[k] =
          centre + axes * Vector3d(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(),
                                   k & 4 ? half.z() : -half.z());
    const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
      ASSERT_FALSE(bruteForceTouches(mesh, corner[f[0]], corner[f[1]], corner[f[2]])) << trial;
      ASSERT_FALSE(bruteForceTouches(mesh, corner[f[0]], corner[f[2]], corner[f[3]])) << trial;
    }
    for (const Vector3d& v : mesh.vertices)
      ASSERT_FALSE(((axes.transpose() * (v - centre)).cwiseAbs().array() <= half.array()).all());
  }
  EXPECT_GT(clear, 500u);
}

}  // namespace
}  // namespace evograsp
