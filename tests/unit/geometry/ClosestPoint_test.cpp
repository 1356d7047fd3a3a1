#include "core/geometry/ClosestPoint.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "core/Errors.h"

namespace evograsp {
namespace {

using Eigen::Vector3d;

void expectNear(const Vector3d& actual, const Vector3d& expected, double tol = 1e-12) {
  EXPECT_LT((actual - expected).norm(), tol)
      << "actual " << actual.transpose() << ", expected " << expected.transpose();
}

// Independent reference: the plane projection when it falls inside, else the best edge point.
Vector3d naiveClosest(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d n = (b - a).cross(c - a);
  const Vector3d q = p - n * (n.dot(p - a) / n.squaredNorm());
  if ((b - a).cross(q - a).dot(n) >= 0 && (c - b).cross(q - b).dot(n) >= 0 &&
      (a - c).cross(q - c).dot(n) >= 0)
    return q;
  Vector3d best = closestPointOnSegment(p, a, b);
  for (const Vector3d& e : {closestPointOnSegment(p, b, c), closestPointOnSegment(p, c, a)})
    if ((p - e).squaredNorm() < (p - best).squaredNorm()) best = e;
  return best;
}

class TriangleRegions : public ::testing::Test {
 protected:
  const Vector3d a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
};

TEST_F(TriangleRegions, VertexRegions) {
  expectNear(closestPointOnTriangle({-1, -1, 1}, a, b, c), a);
  expectNear(closestPointOnTriangle({2, -0.5, 0.3}, a, b, c), b);
  expectNear(closestPointOnTriangle({-0.5, 2, -1}, a, b, c), c);
}

TEST_F(TriangleRegions, EdgeRegions) {
  expectNear(closestPointOnTriangle({0.5, -1, 2}, a, b, c), {0.5, 0, 0});
  expectNear(closestPointOnTriangle({-1, 0.3, 0}, a, b, c), {0, 0.3, 0});
  expectNear(closestPointOnTriangle({1, 1, 5}, a, b, c), {0.5, 0.5, 0});
}

TEST_F(TriangleRegions, FaceRegionOnBothSides) {
  expectNear(closestPointOnTriangle({0.2, 0.3, -4}, a, b, c), {0.2, 0.3, 0});
  expectNear(closestPointOnTriangle({0.2, 0.3, 4}, a, b, c), {0.2, 0.3, 0});
  expectNear(closestPointOnTriangle({0.1, 0.1, 0}, a, b, c), {0.1, 0.1, 0});
}

TEST_F(TriangleRegions, CornerOrderDoesNotMatter) {
  const Vector3d p(0.9, 0.8, -0.3);
  const Vector3d expected(0.55, 0.45, 0);
  expectNear(closestPointOnTriangle(p, a, b, c), expected);
  expectNear(closestPointOnTriangle(p, c, a, b), expected);
  expectNear(closestPointOnTriangle(p, b, a, c), expected);
}

TEST(DegenerateTriangle, CollinearCornersActLikeTheirSegment) {
  const Vector3d a(0, 0, 0), b(2, 0, 0), m(1, 0, 0);
  // Each corner in turn is the middle one.
  for (const auto& [x, y, z] : {std::tuple{a, b, m}, std::tuple{m, a, b}, std::tuple{a, m, b}}) {
    expectNear(closestPointOnTriangle({0.5, 3, 0}, x, y, z), {0.5, 0, 0});
    expectNear(closestPointOnTriangle({-1, 1, 1}, x, y, z), a);
    expectNear(closestPointOnTriangle({5, 0, -1}, x, y, z), b);
  }
}

TEST(DegenerateTriangle, RepeatedCorners) {
  const Vector3d a(1, 2, 3), b(4, 2, 3);
  for (const auto& [x, y, z] : {std::tuple{a, a, b}, std::tuple{a, b, a}, std::tuple{b, a, a}}) {
    expectNear(closestPointOnTriangle({2, 5, 3}, x, y, z), {2, 2, 3});
    expectNear(closestPointOnTriangle({0, 2, 3}, x, y, z), a);
  }
  expectNear(closestPointOnTriangle({7, 7, 7}, a, a, a), a);
}

TEST(DegenerateTriangle, SliverKeepsItsFace) {
  // Height 1e-9 over a 10 mm base: too thin for Ericson's barycentrics.
  const Vector3d a(0, 0, 0), b(10, 0, 0), c(5, 1e-9, 0);
  const Vector3d q = closestPointOnTriangle({5, 0.5e-9, 3}, a, b, c);
  EXPECT_NEAR(q.z(), 0.0, 1e-15);
  EXPECT_NEAR(q.x(), 5.0, 1e-12);
  expectNear(closestPointOnTriangle({5, 1, 0}, a, b, c), c, 1e-12);
  expectNear(closestPointOnTriangle({-3, 0, 4}, a, b, c), a, 1e-12);
  EXPECT_TRUE(closestPointOnTriangle({1, 2, 3}, a, b, c).allFinite());
}

TEST(ClosestPointOnTriangle, MatchesNaiveReferenceOnRandomTriangles) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  const auto rnd = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 20000; ++i) {
    const Vector3d a = rnd(), b = rnd(), c = rnd(), p = 2 * rnd();
    const Vector3d q = closestPointOnTriangle(p, a, b, c);
    const Vector3d r = naiveClosest(p, a, b, c);
    ASSERT_NEAR((p - q).norm(), (p - r).norm(), 1e-9) << "case " << i;
    ASSERT_LT((q - r).norm(), 1e-6) << "case " << i;
  }
}

TEST(ClosestPointBruteForce, UnitCubeDistances) {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  const auto check = [&](const Vector3d& p, double expected) {
    const ClosestPointResult r = closestPointBruteForce(cube, p);
    EXPECT_NEAR(r.distance, expected, 1e-12) << p.transpose();
    EXPECT_NEAR((r.point - p).norm(), r.distance, 1e-12);
    ASSERT_GE(r.triangle, 0);
    ASSERT_LT(r.triangle, 12);
  };
  check({0.5, 0.5, 0.5}, 0.5);           // centre: every face at 0.5
  check({0.5, 0.5, 3}, 2);               // above the top face
  check({0.2, 0.9, 0.5}, 0.1);           // inside, near y = 1
  check({2, 2, 2}, std::sqrt(3.0));      // corner region
  check({-1, -1, 0.5}, std::sqrt(2.0));  // edge region
  check({1, 0.3, 0.7}, 0);               // on a face
}

TEST(ClosestPointBruteForce, TiesGoToTheLowestTriangle) {
  TriangleMesh two;
  two.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 5}, {1, 0, 5}, {0, 1, 5}};
  two.triangles = {{3, 4, 5}, {0, 1, 2}};
  EXPECT_EQ(closestPointBruteForce(two, {0.2, 0.2, 2.5}).triangle, 0);
  EXPECT_EQ(closestPointBruteForce(two, {0.2, 0.2, 1}).triangle, 1);
}

TEST(ClosestPointBruteForce, EmptyMeshThrows) {
  EXPECT_THROW(closestPointBruteForce(TriangleMesh{}, Vector3d::Zero()), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
