#include "core/geometry/MeshDistanceField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <thread>
#include <utility>

#include "core/Errors.h"

namespace evograsp {
namespace {

using Eigen::Vector3d;

TriangleMesh makeTorus(double major, double minor, int segments, int rings) {
  TriangleMesh mesh;
  const double two_pi = 2.0 * M_PI;
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < rings; ++j) {
      const double u = two_pi * i / segments, v = two_pi * j / rings;
      mesh.vertices.emplace_back((major + minor * std::cos(v)) * std::cos(u),
                                 (major + minor * std::cos(v)) * std::sin(u), minor * std::sin(v));
    }
  for (int i = 0; i < segments; ++i)
    for (int j = 0; j < rings; ++j) {
      const int a = i * rings + j, b = ((i + 1) % segments) * rings + j;
      const int c = ((i + 1) % segments) * rings + (j + 1) % rings, d = i * rings + (j + 1) % rings;
      mesh.triangles.emplace_back(a, b, c);
      mesh.triangles.emplace_back(a, c, d);
    }
  return mesh;
}

// Icosahedron subdivided `levels` times, vertices pushed onto the sphere.
TriangleMesh makeSphere(double radius, int levels) {
  TriangleMesh mesh;
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  for (const Vector3d& v :
       {Vector3d(-1, t, 0), Vector3d(1, t, 0), Vector3d(-1, -t, 0), Vector3d(1, -t, 0),
        Vector3d(0, -1, t), Vector3d(0, 1, t), Vector3d(0, -1, -t), Vector3d(0, 1, -t),
        Vector3d(t, 0, -1), Vector3d(t, 0, 1), Vector3d(-t, 0, -1), Vector3d(-t, 0, 1)})
    mesh.vertices.push_back(radius * v.normalized());
  mesh.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                    {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                    {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                    {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::vector<Eigen::Vector3i> next;
    for (const auto& tri : mesh.triangles) {
      int mid[3];
      for (int k = 0; k < 3; ++k) {
        // Duplicated midpoints are harmless here: the distance does not care about topology.
        const Vector3d m = 0.5 * (mesh.vertices[tri[k]] + mesh.vertices[tri[(k + 1) % 3]]);
        mesh.vertices.push_back(radius * m.normalized());
        mid[k] = static_cast<int>(mesh.vertices.size()) - 1;
      }
      next.emplace_back(tri[0], mid[0], mid[2]);
      next.emplace_back(tri[1], mid[1], mid[0]);
      next.emplace_back(tri[2], mid[2], mid[1]);
      next.emplace_back(mid[0], mid[1], mid[2]);
    }
    mesh.triangles = std::move(next);
  }
  return mesh;
}

// Box [lo, hi] as 12 triangles.
TriangleMesh makeBox(const Vector3d& lo, const Vector3d& hi) {
  TriangleMesh box;
  for (int i = 0; i < 8; ++i)
    box.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(),
                              i & 4 ? hi.z() : lo.z());
  box.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                   {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return box;
}

// An L-shaped solid (two overlapping boxes' surfaces) plus a degenerate and a duplicated triangle.
TriangleMesh makeLShape() {
  TriangleMesh mesh = makeBox({0, 0, 0}, {80, 20, 30});
  appendMesh(mesh, makeBox({0, 0, 0}, {20, 90, 30}));
  mesh.vertices.emplace_back(40, 40, 15);
  mesh.vertices.emplace_back(50, 50, 15);
  mesh.vertices.emplace_back(60, 60, 15);
  const int n = static_cast<int>(mesh.vertices.size());
  mesh.triangles.emplace_back(n - 3, n - 2, n - 1);  // collinear: a segment in the notch
  mesh.triangles.emplace_back(n - 3, n - 3, n - 1);
  mesh.triangles.push_back(mesh.triangles[3]);
  return mesh;
}

Vector3d uniformIn(std::mt19937& rng, const Aabb& box) {
  std::uniform_real_distribution<double> u(0, 1);
  const Vector3d s(u(rng), u(rng), u(rng));
  return box.min + s.cwiseProduct(box.max - box.min);
}

// Compares the field with brute force; returns how many points were checked.
int crossCheck(const TriangleMesh& mesh, const MeshDistanceField& field, const Aabb& box, int n,
               std::mt19937& rng) {
  for (int i = 0; i < n; ++i) {
    const Vector3d p = uniformIn(rng, box);
    const ClosestPointResult ref = closestPointBruteForce(mesh, p);
    const ClosestPointResult got = field.closest(p);
    EXPECT_NEAR(got.distance, ref.distance, 1e-9) << "at " << p.transpose();
    if (std::abs(got.distance - ref.distance) > 1e-9) return i;
    EXPECT_GE(got.triangle, 0);
    if (got.triangle < 0) return i;
    // The reported point lies on the reported triangle at the reported distance.
    const auto t = static_cast<std::size_t>(got.triangle);
    const Vector3d q =
        closestPointOnTriangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
    EXPECT_LT((q - got.point).norm(), 1e-9);
    EXPECT_NEAR((p - got.point).norm(), got.distance, 1e-9);
  }
  return n;
}

Aabb grown(Aabb box, double by) {
  box.min.array() -= by;
  box.max.array() += by;
  return box;
}

TEST(MeshDistanceField, TorusMatchesBruteForceEverywhere) {
  const TriangleMesh torus = makeTorus(40, 15, 48, 24);  // 2304 triangles, 110 mm across
  const MeshDistanceField field(torus);
  std::mt19937 rng(11);
  const Aabb mesh_box = boundingBox(torus);
  // Near the surface (mostly inside the fine grid), the fine grid, the coarse grid, beyond it.
  EXPECT_EQ(crossCheck(torus, field, grown(mesh_box, 5), 8000, rng), 8000);
  EXPECT_EQ(crossCheck(torus, field, field.fineBounds(), 6000, rng), 6000);
  EXPECT_EQ(crossCheck(torus, field, field.coarseBounds(), 6000, rng), 6000);
  EXPECT_EQ(crossCheck(torus, field, grown(field.coarseBounds(), 2000), 2000, rng), 2000);
}

// The middle grid answers exactly too, and the plane bounds (fine and middle grids) never
// exceed the true distance, while staying close to it near a smooth surface.
TEST(MeshDistanceField, MiddleGridAndTightBoundsAreExactAndBelowTheDistance) {
  const TriangleMesh torus = makeTorus(40, 15, 48, 24);
  const TriangleMesh shape = makeLShape();
  for (const TriangleMesh* mesh : {&torus, &shape}) {
    const MeshDistanceField field(*mesh);
    ASSERT_GT(field.midCellMm(), 0.0);
    std::mt19937 rng(5);
    EXPECT_EQ(crossCheck(*mesh, field, field.midBounds(), 4000, rng), 4000);
    double slack_near = 0;
    int near_count = 0;
    for (const Aabb& box : {grown(boundingBox(*mesh), 3), field.fineBounds(), field.midBounds(),
                            field.coarseBounds()}) {
      for (int i = 0; i < 20000; ++i) {
        const Vector3d p = uniformIn(rng, box);
        const double exact = closestPointBruteForce(*mesh, p).distance;
        const double tight = field.tightLowerBound(p);
        ASSERT_LE(tight, exact) << "at " << p.transpose();
        EXPECT_GE(tight, 0.0);
        if (mesh == &torus && exact < 3.0) {
          slack_near += exact - tight;
          ++near_count;
        }
      }
    }
    // The centre bound alone loses ~1 mm on average at 2 mm cells.
    if (near_count > 0) {
      EXPECT_LT(slack_near / near_count, 0.5);
    }
  }
}

// A cone of many thin sides: far above the apex every side's closest point is the apex, so the
// outer cells there need one candidate, not one per side, and the answer is the apex itself.
TEST(MeshDistanceField, SidesSharingTheClosestVertexAreOneCandidate) {
  TriangleMesh cone;
  constexpr int kSides = 48;
  cone.vertices.emplace_back(0, 0, 40);  // apex
  cone.vertices.emplace_back(0, 0, 0);   // base centre
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * M_PI * i / kSides;
    cone.vertices.emplace_back(10 * std::cos(a), 10 * std::sin(a), 0);
  }
  for (int i = 0; i < kSides; ++i) {
    const int j = 2 + i, k = 2 + (i + 1) % kSides;
    cone.triangles.emplace_back(0, j, k);
    cone.triangles.emplace_back(1, k, j);
  }
  const MeshDistanceField field(cone, {2, 5, 10, 300});
  std::mt19937 rng(8);
  EXPECT_EQ(crossCheck(cone, field, field.coarseBounds(), 6000, rng), 6000);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int i = 0; i < 500; ++i) {
    const Vector3d p(u(rng), u(rng), 250 + u(rng));
    const ClosestPointResult r = field.closest(p);
    ASSERT_EQ(r.point, cone.vertices[0]) << p.transpose();
    ASSERT_NEAR(r.distance, (p - cone.vertices[0]).norm(), 1e-12);
    ASSERT_GE(r.triangle, 0);
    ASSERT_EQ(cone.triangles[static_cast<std::size_t>(r.triangle)][0], 0);  // a side
  }
  // Without merging, each of the outer cells above the cone would list all 48 sides.
  const Aabb outer = field.coarseBounds();
  const double cells = (outer.size() / field.coarseCellMm()).prod();
  std::cout << field.coarseCandidateCount() / cells << " candidates per outer cell\n";
  EXPECT_LT(field.coarseCandidateCount(), 6 * cells);
}

TEST(MeshDistanceField, LShapeWithDegenerateTrianglesMatchesBruteForce) {
  const TriangleMesh shape = makeLShape();
  const MeshDistanceField field(shape, {1.5, 10, 6, 200});
  std::mt19937 rng(5);
  EXPECT_EQ(crossCheck(shape, field, field.fineBounds(), 10000, rng), 10000);
  EXPECT_EQ(crossCheck(shape, field, field.coarseBounds(), 6000, rng), 6000);
  EXPECT_EQ(crossCheck(shape, field, grown(field.coarseBounds(), 300), 4000, rng), 4000);
}

TEST(MeshDistanceField, PointsOnCellFacesAndCorners) {
  const TriangleMesh torus = makeTorus(30, 10, 24, 12);
  const MeshDistanceField field(torus, {3, 12, 9, 60});
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 200);
  const std::pair<Aabb, double> grids[] = {{field.fineBounds(), field.fineCellMm()},
                                           {field.coarseBounds(), field.coarseCellMm()}};
  for (const auto& [box, cell] : grids) {
    for (int i = 0; i < 3000; ++i) {
      // Grid nodes exactly: the query sits on a face, an edge or a corner of its cells.
      Vector3d p = box.min;
      for (int k = 0; k < 3; ++k) {
        const int nodes = static_cast<int>(std::lround(box.size()[k] / cell)) + 1;
        p[k] += cell * (pick(rng) % nodes);
      }
      const double ref = closestPointBruteForce(torus, p).distance;
      ASSERT_NEAR(field.distance(p), ref, 1e-9) << "at " << p.transpose();
    }
  }
}

TEST(MeshDistanceField, SphereDistancesAreAnalytic) {
  const double radius = 50;
  const TriangleMesh sphere = makeSphere(radius, 3);  // 1280 triangles
  // The polyhedron lies between its inradius and the sphere.
  double inradius = radius;
  for (std::size_t t = 0; t < sphere.triangleCount(); ++t)
    inradius = std::min(inradius, closestPointOnTriangle(Vector3d::Zero(), sphere.corner(t, 0),
                                                         sphere.corner(t, 1), sphere.corner(t, 2))
                                      .norm());
  ASSERT_GT(inradius, 0.99 * radius);
  const MeshDistanceField field(sphere);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> r(radius + 0.01, 800);
  for (int i = 0; i < 3000; ++i) {
    const Vector3d dir =
        uniformIn(rng, grown(Aabb{Vector3d::Zero(), Vector3d::Zero()}, 1)).normalized();
    const double rho = r(rng);
    const double d = field.distance(rho * dir);
    ASSERT_GE(d, rho - radius - 1e-9);
    ASSERT_LE(d, rho - inradius + 1e-9);
  }
  EXPECT_NEAR(field.distance(Vector3d::Zero()), inradius, 1e-9);
}

TEST(MeshDistanceField, UnitCube) {
  const TriangleMesh cube = makeBox({0, 0, 0}, {1, 1, 1});
  const MeshDistanceField field(cube, {0.1, 2, 0.5, 50});
  EXPECT_NEAR(field.distance({0.5, 0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(field.distance({0.5, 0.5, 3}), 2, 1e-12);
  EXPECT_NEAR(field.distance({2, 2, 2}), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(field.distance({-20, 0.5, 0.5}), 20, 1e-12);
  EXPECT_NEAR(field.distance({100, 100, 0.5}), std::hypot(99.0, 99.0), 1e-9);
  const ClosestPointResult on = field.closest({0.25, 0.75, 1});
  EXPECT_NEAR(on.distance, 0, 1e-15);
  EXPECT_LT((on.point - Vector3d(0.25, 0.75, 1)).norm(), 1e-15);
}

TEST(MeshDistanceField, TinyCellsAreEnlargedAndStayExact) {
  const TriangleMesh torus = makeTorus(40, 15, 24, 12);
  const MeshDistanceField field(torus, {0.05, 20, 8, 100});
  EXPECT_GT(field.fineCellMm(), 0.05);
  EXPECT_LT(field.memoryBytes(), 400u << 20);
  std::mt19937 rng(9);
  EXPECT_EQ(crossCheck(torus, field, field.fineBounds(), 1000, rng), 1000);
}

TEST(MeshDistanceField, ConcurrentQueriesAgree) {
  const TriangleMesh torus = makeTorus(40, 15, 32, 16);
  const MeshDistanceField field(torus);
  std::vector<Vector3d> points;
  std::mt19937 rng(4);
  for (int i = 0; i < 4000; ++i) points.push_back(uniformIn(rng, grown(boundingBox(torus), 100)));
  std::vector<double> a(points.size()), b(points.size());
  std::thread other([&] {
    for (std::size_t i = 0; i < points.size(); ++i) a[i] = field.distance(points[i]);
  });
  for (std::size_t i = 0; i < points.size(); ++i) b[i] = field.distance(points[i]);
  other.join();
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_EQ(a[i], b[i]);
}

// Three threads meet unfilled bricks together; each brick is filled by one of them, and every
// answer equals the field filled at once.
TEST(MeshDistanceField, ConcurrentQueriesFillBricksOnDemandAlike) {
  const TriangleMesh torus = makeTorus(40, 15, 32, 16);
  const MeshDistanceField now(torus);
  const MeshDistanceField lazy(torus, {}, nullptr, FieldFill::OnDemand);
  std::vector<Vector3d> points;
  std::mt19937 rng(6);
  // A prime count, so that every stride below visits every point.
  for (int i = 0; i < 2999; ++i) points.push_back(uniformIn(rng, grown(boundingBox(torus), 60)));
  std::vector<std::vector<double>> got(3, std::vector<double>(points.size()));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 3; ++t)
    threads.emplace_back([&, t] {
      // Each in its own order, so that they collide on bricks at different moments.
      for (std::size_t k = 0; k < points.size(); ++k) {
        const std::size_t i = (k * (2 * t + 1) + 977 * t) % points.size();
        got[t][i] = lazy.distance(points[i]) + lazy.tightLowerBound(points[i]);
      }
    });
  for (std::thread& thread : threads) thread.join();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double expected = now.distance(points[i]) + now.tightLowerBound(points[i]);
    for (std::size_t t = 0; t < 3; ++t) ASSERT_EQ(got[t][i], expected) << i;
  }
}

TEST(MeshDistanceField, RejectsBadInput) {
  const TriangleMesh cube = makeBox({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW(MeshDistanceField(TriangleMesh{}), InvalidArgument);
  EXPECT_THROW(MeshDistanceField(cube, {0, 20, 8, 700}), InvalidArgument);
  EXPECT_THROW(MeshDistanceField(cube, {-1, 20, 8, 700}), InvalidArgument);
  EXPECT_THROW(MeshDistanceField(cube, {2, 20, 0, 700}), InvalidArgument);
  EXPECT_THROW(MeshDistanceField(cube, {2, -1, 8, 700}), InvalidArgument);
  TriangleMesh broken = cube;
  broken.triangles[0][1] = 99;
  EXPECT_THROW(MeshDistanceField{broken}, InvalidArgument);
  const MeshDistanceField field(cube);
  EXPECT_THROW(field.closest(Vector3d::Constant(std::nan(""))), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
