#include "core/collision/SphereCover.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/Errors.h"
#include "support/TestMeshes.h"

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh box(const Eigen::Vector3d& size) { return test::boxMesh(size); }

// Latitude-longitude sphere: pole caps of thin triangles and wide ones at the equator.
TriangleMesh uvSphere(double radius, int rings, int segments, const Eigen::Vector3d& center) {
  TriangleMesh m;
  m.vertices.push_back(center + Eigen::Vector3d(0, 0, -radius));
  for (int r = 1; r < rings; ++r) {
    const double theta = kPi * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double phi = 2 * kPi * s / segments;
      m.vertices.push_back(center + radius * Eigen::Vector3d(std::sin(theta) * std::cos(phi),
                                                             std::sin(theta) * std::sin(phi),
                                                             -std::cos(theta)));
    }
  }
  m.vertices.push_back(center + Eigen::Vector3d(0, 0, radius));
  const int top = static_cast<int>(m.vertices.size()) - 1;
  const auto at = [&](int ring, int s) { return 1 + (ring - 1) * segments + s % segments; };
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(0, at(1, s + 1), at(1, s));
  for (int r = 1; r + 1 < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(at(r, s), at(r, s + 1), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r + 1, s));
    }
  for (int s = 0; s < segments; ++s)
    m.triangles.emplace_back(top, at(rings - 1, s), at(rings - 1, s + 1));
  return m;
}

// Uniform points on the triangles (area-weighted triangle, uniform barycentric), plus every
// vertex and edge midpoint, where a cover built from centres alone would leak first.
std::vector<Eigen::Vector3d> surfaceSamples(const TriangleMesh& m, int count, unsigned seed) {
  std::vector<double> cumulative;
  double total = 0.0;
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    total += 0.5 * (m.corner(t, 1) - m.corner(t, 0)).cross(m.corner(t, 2) - m.corner(t, 0)).norm();
    cumulative.push_back(total);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) {
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total);
    const std::size_t t = std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()),
                                                m.triangles.size() - 1);
    double a = u(rng), b = u(rng);
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    points.push_back(m.corner(t, 0) + a * (m.corner(t, 1) - m.corner(t, 0)) +
                     b * (m.corner(t, 2) - m.corner(t, 0)));
  }
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      points.push_back(m.corner(t, k));
      points.push_back(0.5 * (m.corner(t, k) + m.corner(t, (k + 1) % 3)));
    }
  return points;
}

// Number of points outside every sphere.
int uncovered(const std::vector<Sphere>& spheres, const std::vector<Eigen::Vector3d>& points) {
  int missing = 0;
  for (const auto& p : points) {
    bool inside = false;
    for (const auto& s : spheres)
      if ((p - s.center).norm() <= s.radius) {
        inside = true;
        break;
      }
    missing += !inside;
  }
  return missing;
}

void expectRadiiAtMost(const std::vector<Sphere>& spheres, double max_radius) {
  for (const auto& s : spheres) {
    EXPECT_GT(s.radius, 0.0);
    EXPECT_LE(s.radius, max_radius);
  }
}

TEST(SphereCover, CoversTessellatedSphere) {
  const TriangleMesh m = uvSphere(30.0, 24, 48, {5.0, -3.0, 12.0});
  for (double r : {2.0, 6.0, 25.0}) {
    const auto spheres = coverWithSpheres(m, r);
    ASSERT_FALSE(spheres.empty());
    expectRadiiAtMost(spheres, r);
    EXPECT_EQ(uncovered(spheres, surfaceSamples(m, 10000, 1)), 0) << "max radius " << r;
  }
}

TEST(SphereCover, CoversLongThinBox) {
  // Twelve triangles 200 mm long: covering only the corners would leave the middle exposed.
  const TriangleMesh m = box({200.0, 4.0, 2.0});
  for (double r : {1.5, 5.0, 30.0}) {
    const auto spheres = coverWithSpheres(m, r);
    expectRadiiAtMost(spheres, r);
    EXPECT_EQ(uncovered(spheres, surfaceSamples(m, 10000, 2)), 0) << "max radius " << r;
    // Along 200 mm, spheres of radius r need at least 200 / 2r of them.
    EXPECT_GE(static_cast<double>(spheres.size()), 200.0 / (2.0 * r)) << r;
  }
}

TEST(SphereCover, SphereCountFollowsAreaNotTriangleCount) {
  // 4416 small triangles on a 30 mm sphere: with 10 mm spheres the cover is grid-bound.
  const TriangleMesh m = uvSphere(30.0, 48, 96, Eigen::Vector3d::Zero());
  const auto spheres = coverWithSpheres(m, 10.0);
  EXPECT_LT(spheres.size(), 200u);
  EXPECT_LT(spheres.size(), m.triangleCount() / 10);
}

TEST(SphereCover, CullsFarObjectAndKeepsNearOne) {
  // The use the cover exists for: a link is clear of an object when none of its spheres
  // touches the object's bounding sphere.
  const TriangleMesh link = box({60.0, 20.0, 15.0});
  const auto cover = coverWithSpheres(link, 8.0);
  const TriangleMesh object = uvSphere(40.0, 16, 32, Eigen::Vector3d::Zero());
  const Sphere bound = boundingSphere(object);
  const auto touchesAny = [&](const Eigen::Isometry3d& X) {
    for (const auto& s : cover)
      if (spheresOverlap(transformSphere(s, X), bound)) return true;
    return false;
  };
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  // Bottom face 3 mm into the bound: a surface point lies in it, so some sphere must touch it.
  X.translation() = Eigen::Vector3d(0.0, 0.0, 40.0 + 7.5 - 3.0);
  EXPECT_TRUE(touchesAny(X));
  // 17 mm clear: every sphere point is within 2 * 8 mm of the link surface.
  X.translation() = Eigen::Vector3d(0.0, 0.0, 40.0 + 7.5 + 17.0);
  EXPECT_FALSE(touchesAny(X));
}

TEST(SphereCover, BoundingSphereContainsEveryVertex) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 10.0);
  TriangleMesh cloud;
  for (int i = 0; i < 3000; ++i) cloud.vertices.emplace_back(n(rng), 3 * n(rng), 0.2 * n(rng) + 50);
  for (int i = 0; i + 2 < 3000; i += 3) cloud.triangles.emplace_back(i, i + 1, i + 2);
  const TriangleMesh meshes[] = {box({200.0, 4.0, 2.0}), uvSphere(30.0, 24, 48, {1, 2, 3}), cloud};
  for (const auto& m : meshes) {
    const Sphere s = boundingSphere(m);
    double farthest = 0.0;
    for (const auto& v : m.vertices) {
      EXPECT_LE((v - s.center).norm(), s.radius);
      farthest = std::max(farthest, (v - s.center).norm());
    }
    // Not loose: the optimum lies between D/2 and 0.61 D (Jung), a sphere around any one vertex
    // would need up to D.
    double diameter = 0.0;
    for (const auto& v : m.vertices)
      for (const auto& w : m.vertices) diameter = std::max(diameter, (v - w).norm());
    EXPECT_LE(s.radius, 0.7 * diameter);
    EXPECT_LE(s.radius - farthest, 1e-9 * s.radius) << "radius not tight to its own centre";
  }
  const Sphere sphere_bound = boundingSphere(uvSphere(30.0, 24, 48, {1, 2, 3}));
  EXPECT_NEAR(sphere_bound.radius, 30.0, 0.3);
  EXPECT_NEAR((sphere_bound.center - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 0.3);
  const Sphere box_bound = boundingSphere(box({200.0, 4.0, 2.0}));
  EXPECT_NEAR(box_bound.radius, 0.5 * std::sqrt(200.0 * 200 + 16 + 4), 1e-6);
}

TEST(SphereCover, OverlapCountsTouching) {
  const Sphere a{{0, 0, 0}, 1.0};
  EXPECT_TRUE(spheresOverlap(a, Sphere{{2.0, 0, 0}, 1.0}));
  EXPECT_FALSE(spheresOverlap(a, Sphere{{2.0 + 1e-9, 0, 0}, 1.0}));
  EXPECT_TRUE(spheresOverlap(a, Sphere{{0.1, 0, 0}, 0.2}));  // nested
}

TEST(SphereCover, RejectsBadInput) {
  TriangleMesh empty;
  EXPECT_THROW(boundingSphere(empty), InvalidArgument);
  EXPECT_THROW(coverWithSpheres(empty, 5.0), InvalidArgument);
  TriangleMesh m = box({1, 1, 1});
  EXPECT_THROW(coverWithSpheres(m, 0.0), InvalidArgument);
  EXPECT_THROW(coverWithSpheres(m, -1.0), InvalidArgument);
  EXPECT_THROW(coverWithSpheres(m, std::nan("")), InvalidArgument);
  EXPECT_THROW(coverWithSpheres(m, 1e-9), InvalidArgument);  // would need ~1e17 pieces
  m.triangles[0][1] = 42;
  try {
    boundingSphere(m);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 42"), std::string::npos) << e.what();
  }
  EXPECT_THROW(coverWithSpheres(m, 5.0), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
