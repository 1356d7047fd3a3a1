#include "core/collision/MeshCollision.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "core/Errors.h"
#include "support/TestMeshes.h"

namespace evograsp {
namespace {

constexpr double kPi = 3.14159265358979323846;

TriangleMesh box(const Eigen::Vector3d& size) { return test::boxMesh(size); }

TriangleMesh unitCube() {
  return box(Eigen::Vector3d::Ones());
}

Eigen::Isometry3d at(const Eigen::Vector3d& p,
                     const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

Eigen::Isometry3d alongX(double x) {
  return at(Eigen::Vector3d(x, 0.0, 0.0));
}

// Rotates (1,1,1) onto -x: the cube then points a corner at the origin, √3/2 from its centre.
Eigen::Quaterniond cornerTowardsMinusX() {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::Ones().normalized(),
                                            -Eigen::Vector3d::UnitX());
}

Eigen::Quaterniond yaw45() {
  return Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 4, Eigen::Vector3d::UnitZ()));
}

class CubePair : public ::testing::Test {
 protected:
  CollisionMesh a{unitCube()};
  CollisionMesh b{unitCube()};
  CollisionScratch scratch;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();

  bool collide(const Eigen::Isometry3d& X_WB) { return meshesCollide(a, I, b, X_WB, scratch); }
  double distance(const Eigen::Isometry3d& X_WB) { return meshDistance(a, I, b, X_WB); }
};

TEST_F(CubePair, BuildsTreeAndBound) {
  EXPECT_EQ(a.triangleCount(), 12u);
  EXPECT_EQ(a.vertexCount(), 8u);
  EXPECT_GE(a.boundRadius(), std::sqrt(3.0) / 2);
  EXPECT_LE(a.boundRadius(), std::sqrt(3.0) / 2 * 1.01);
}

TEST_F(CubePair, SeparatedAlongXDoesNotCollide) {
  EXPECT_FALSE(collide(alongX(1.5)));
  EXPECT_FALSE(collide(alongX(-1.5)));
  EXPECT_NEAR(distance(alongX(1.5)), 0.5, 1e-12);
}

TEST_F(CubePair, FaceToFaceTouchingCollides) {
  EXPECT_TRUE(collide(alongX(1.0)));
  EXPECT_TRUE(collide(alongX(-1.0)));
  EXPECT_NEAR(distance(alongX(1.0)), 0.0, 1e-12);
}

TEST_F(CubePair, OverlappingCollidesWithZeroDistance) {
  EXPECT_TRUE(collide(alongX(0.5)));
  EXPECT_EQ(distance(alongX(0.5)), 0.0);
}

TEST_F(CubePair, JustApartAndJustOverlappingAreTellApart) {
  EXPECT_FALSE(collide(alongX(1.0 + 1e-9)));
  EXPECT_TRUE(collide(alongX(1.0 - 1e-9)));
  EXPECT_NEAR(distance(alongX(1.0 + 1e-6)), 1e-6, 1e-12);
}

TEST_F(CubePair, EdgeTouchingAfterYawCollides) {
  // Yawed by 45°, b's vertical edge reaches √2/2 towards a's face at x = 0.5.
  const double contact = 0.5 + std::sqrt(0.5);
  EXPECT_FALSE(collide(at({contact + 1e-7, 0, 0}, yaw45())));
  EXPECT_TRUE(collide(at({contact - 1e-7, 0, 0}, yaw45())));
  EXPECT_NEAR(distance(at({contact + 0.25, 0, 0}, yaw45())), 0.25, 1e-12);
}

TEST_F(CubePair, CornerFirstDistanceIsAnalytic) {
  const double contact = 0.5 + std::sqrt(3.0) / 2;
  for (double gap : {0.3, 0.01, 1e-4}) {
    const auto X = at({contact + gap, 0.1, -0.2}, cornerTowardsMinusX());
    EXPECT_FALSE(collide(X)) << gap;
    EXPECT_NEAR(distance(X), gap, 1e-9) << gap;
  }
  EXPECT_TRUE(collide(at({contact - 1e-4, 0.1, -0.2}, cornerTowardsMinusX())));
  EXPECT_EQ(distance(at({contact - 1e-4, 0.1, -0.2}, cornerTowardsMinusX())), 0.0);
}

TEST_F(CubePair, YawedCubeStackedOnTopTouchesFaceToFace) {
  // b's bottom face, a diamond after the yaw, lies in a's top face plane and overlaps it.
  EXPECT_TRUE(collide(at({0, 0, 1.0}, yaw45())));
  EXPECT_FALSE(collide(at({0, 0, 1.0 + 1e-9}, yaw45())));
  EXPECT_NEAR(distance(at({0, 0, 1.3}, yaw45())), 0.3, 1e-12);
  // Slid sideways in the shared plane until only the diamond's tip is over a. Coplanar and
  // apart: only in-plane edge normals separate these, the face normals and edge crosses cannot.
  const double tip = 0.5 + std::sqrt(0.5);
  EXPECT_TRUE(collide(at({tip - 1e-7, 0, 1.0}, yaw45())));
  EXPECT_FALSE(collide(at({tip + 1e-7, 0, 1.0}, yaw45())));
}

TEST_F(CubePair, ClosestPointsAreInWorldFrameAndOnTheSurfaces) {
  // Both cubes moved by one common, arbitrary rigid motion: distances and witness points must
  // follow it, which fails if FCL's points were left in either mesh's local frame.
  const Eigen::Isometry3d M =
      at({3.0, -2.0, 7.0},
         Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())));
  Eigen::Vector3d pa, pb;
  const double d = meshDistance(a, M, b, M * alongX(1.5), &pa, &pb);
  EXPECT_NEAR(d, 0.5, 1e-12);
  EXPECT_NEAR((pa - pb).norm(), 0.5, 1e-9);
  const Eigen::Vector3d la = M.inverse() * pa, lb = M.inverse() * pb;
  EXPECT_NEAR(la.x(), 0.5, 1e-9);
  EXPECT_NEAR(lb.x(), 1.0, 1e-9);
  EXPECT_LE(la.tail<2>().cwiseAbs().maxCoeff(), 0.5 + 1e-9);
  EXPECT_LE(lb.tail<2>().cwiseAbs().maxCoeff(), 0.5 + 1e-9);
}

TEST_F(CubePair, PosesOfBothMeshesMatter) {
  // Same relative placement expressed through X_WA instead of X_WB.
  EXPECT_FALSE(meshesCollide(a, alongX(-1.5), b, I, scratch));
  EXPECT_TRUE(meshesCollide(a, alongX(-0.5), b, I, scratch));
  EXPECT_NEAR(meshDistance(a, alongX(-1.5), b, I), 0.5, 1e-12);
}

TEST(MeshCollision, NestedWithoutCrossingIsNotACollision) {
  // GraspIt!'s semantics: only intersecting triangles count, so a body wholly inside another is
  // legal, and its distance is the gap between the two surfaces.
  const CollisionMesh outer(box(Eigen::Vector3d::Constant(10.0)));
  const CollisionMesh inner(unitCube());
  const auto I = Eigen::Isometry3d::Identity();
  EXPECT_FALSE(meshesCollide(outer, I, inner, I));
  EXPECT_FALSE(meshesCollide(inner, I, outer, I));
  EXPECT_NEAR(meshDistance(outer, I, inner, I), 4.5, 1e-12);
  // Off centre, a corner pointing at the nearest wall (x = 5): the gap is 5 - 3 - √3/2.
  const auto X =
      at({3.0, 0.0, 0.0}, Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::Ones().normalized(),
                                                             Eigen::Vector3d::UnitX()));
  EXPECT_FALSE(meshesCollide(outer, I, inner, X));
  EXPECT_NEAR(meshDistance(outer, I, inner, X), 5.0 - 3.0 - std::sqrt(3.0) / 2, 1e-9);
  // Pushed through the wall, it collides again.
  EXPECT_TRUE(meshesCollide(outer, I, inner, alongX(4.8)));
}

TEST(MeshCollision, BoundingSphereEarlyOutKeepsTouchingPairs) {
  // Corner to corner the two bounding spheres (radius √3/2 each) touch exactly, and so do the
  // cubes: the early-out must not drop that pair.
  const CollisionMesh a(unitCube());
  const CollisionMesh b(unitCube());
  const auto I = Eigen::Isometry3d::Identity();
  EXPECT_TRUE(meshesCollide(a, I, b, at({1.0, 1.0, 1.0})));
  EXPECT_FALSE(meshesCollide(a, I, b, at({1.0, 1.0, 1.0 + 1e-9})));
  EXPECT_TRUE(meshesCollide(a, I, b, at({1.0, 1.0, 0.0})));  // edge on edge
  EXPECT_FALSE(meshesCollide(a, I, b, alongX(100.0)));
  EXPECT_NEAR(meshDistance(a, I, b, alongX(100.0)), 99.0, 1e-9);
}

TEST(MeshCollision, ThinPlateAgainstBoxAcrossEveryOrientation) {
  // A 0.01-thick plate swept through a cube at random angles: whenever its centre is inside the
  // cube it must cross the surface or lie inside; centred far outside it must be clear. Checks
  // the leaf test against the distance code on a few hundred generic configurations.
  const CollisionMesh cube(unitCube());
  const CollisionMesh plate(box({2.0, 2.0, 0.01}));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  CollisionScratch scratch;
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const auto X = at({1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)}, q);
    const bool c = meshesCollide(cube, Eigen::Isometry3d::Identity(), plate, X, scratch);
    const double d = meshDistance(cube, Eigen::Isometry3d::Identity(), plate, X);
    EXPECT_EQ(c, d <= 1e-12) << "pose " << i << " distance " << d;
    hits += c;
  }
  EXPECT_GT(hits, 50);  // the sample must exercise both answers
  EXPECT_LT(hits, 390);
}

TEST(MeshCollision, ZeroAreaTrianglesDoNotCollideFromAfar) {
  // A sliver (three collinear points) next to a triangle in the same plane: only the in-plane
  // normal of the sliver separates them.
  TriangleMesh sliver;
  sliver.vertices = {{0.55, -0.5, 0.0}, {1.05, 0.0, 0.0}, {1.55, 0.5, 0.0}};
  sliver.triangles = {{0, 1, 2}};
  TriangleMesh tri;
  tri.vertices = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  tri.triangles = {{0, 1, 2}};
  const CollisionMesh s(sliver), t(tri);
  const auto I = Eigen::Isometry3d::Identity();
  EXPECT_FALSE(meshesCollide(s, I, t, I));
  EXPECT_NEAR(meshDistance(s, I, t, I), 0.05 / std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(meshesCollide(s, alongX(-0.06), t, I));
}

TEST(TrianglesIntersect, SliverBesideTriangleInItsPlane) {
  // Only the sliver's own in-plane normal separates these; a test built on face normals, edge
  // crosses and the other triangle's edge normals reports them intersecting.
  const Eigen::Vector3d s0(0.55, -0.5, 0.0), s1(1.05, 0.0, 0.0), s2(1.55, 0.5, 0.0);
  const Eigen::Vector3d t0(0.0, 0.0, 0.0), t1(1.0, 0.0, 0.0), t2(0.0, 1.0, 0.0);
  EXPECT_FALSE(trianglesIntersect(s0, s1, s2, t0, t1, t2));
  EXPECT_FALSE(trianglesIntersect(t0, t1, t2, s0, s1, s2));
  const Eigen::Vector3d shift(-0.06, 0.0, 0.0);
  EXPECT_TRUE(trianglesIntersect(s0 + shift, s1 + shift, s2 + shift, t0, t1, t2));
}

TEST(TrianglesIntersect, TwoSegmentsAndPoints) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::UnitX(),
                        y = Eigen::Vector3d::UnitY();
  // Collinear segments on the x axis: apart, then overlapping end to end.
  EXPECT_FALSE(trianglesIntersect(o, x, 0.5 * x, 1.1 * x, 2 * x, 1.5 * x));
  EXPECT_TRUE(trianglesIntersect(o, x, 0.5 * x, x, 2 * x, 1.5 * x));
  // Crossing segments in a plane, and the same ones lifted apart.
  EXPECT_TRUE(trianglesIntersect(-x, x, o, -y, y, y));
  EXPECT_FALSE(trianglesIntersect(-x, x, o, -y + 1e-6 * Eigen::Vector3d::UnitZ(),
                                  y + 1e-6 * Eigen::Vector3d::UnitZ(),
                                  y + 1e-6 * Eigen::Vector3d::UnitZ()));
  // A point triangle on a face, beside it, and a point on a point.
  EXPECT_TRUE(trianglesIntersect(0.2 * (x + y), 0.2 * (x + y), 0.2 * (x + y), o, x, y));
  EXPECT_FALSE(trianglesIntersect(0.6 * (x + y), 0.6 * (x + y), 0.6 * (x + y), o, x, y));
  EXPECT_TRUE(trianglesIntersect(x, x, x, x, x, x));
}

TEST(TrianglesIntersect, AgreesWithExactDistanceOnRandomPairs) {
  // FCL's triangle distance is an independent exact computation: intersecting must mean zero
  // distance (up to its rounding: overlapping coplanar pairs come out near 1e-16, not 0).
  // General, coplanar, sliver and point-like pairs; near-touching ones are left out since
  // rounding may flip them.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, tested = 0;
  for (int i = 0; i < 20000; ++i) {
    Eigen::Vector3d p[3], q[3];
    for (auto& v : p) v = {u(rng), u(rng), u(rng)};
    for (auto& v : q) v = {u(rng), u(rng), u(rng)};
    switch (i % 5) {
      case 1:
        p[2] = p[0] + 0.3 * (p[1] - p[0]);
        break;  // sliver
      case 2:
        for (auto* t : {&p, &q})
          for (auto& v : *t) v.z() = 0.25;
        break;  // coplanar
      case 3:
        p[2] = p[0] + 0.3 * (p[1] - p[0]);
        q[2] = q[1] = q[0] + 0.5 * (q[1] - q[0]);
        break;
      case 4:
        for (auto* t : {&p, &q})
          for (auto& v : *t) v.z() = 0.25;
        p[2] = p[1];
        break;
      default:
        break;
    }
    TriangleMesh a, b;
    a.vertices = {p[0], p[1], p[2]};
    a.triangles = {{0, 1, 2}};
    b.vertices = {q[0], q[1], q[2]};
    b.triangles = {{0, 1, 2}};
    const double d = meshDistance(CollisionMesh(a), Eigen::Isometry3d::Identity(), CollisionMesh(b),
                                  Eigen::Isometry3d::Identity());
    const bool c = trianglesIntersect(p[0], p[1], p[2], q[0], q[1], q[2]);
    if (d > 1e-12 && d < 1e-6) continue;  // too close to call either way
    ++tested;
    hits += c;
    ASSERT_EQ(c, d <= 1e-12) << "pair " << i << " (kind " << i % 5 << "), distance " << d;
  }
  EXPECT_GT(tested, 19000);
  EXPECT_GT(hits, 2000);
}

TEST(MeshCollision, FourThreadsAgreeWithSerial) {
  TriangleMesh plate = box({2.0, 0.3, 1.2});
  const CollisionMesh a(unitCube());
  const CollisionMesh b(plate);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < 600; ++i)
    poses.push_back(at({1.6 * u(rng), 1.6 * u(rng), 1.6 * u(rng)},
                       Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized()));

  struct Answer {
    bool collides;
    double distance;
    Eigen::Vector3d pa, pb;
  };
  const auto evaluate = [&](std::size_t i, CollisionScratch& scratch) {
    Answer r;
    r.collides = meshesCollide(a, Eigen::Isometry3d::Identity(), b, poses[i], scratch);
    r.distance = meshDistance(a, Eigen::Isometry3d::Identity(), b, poses[i], &r.pa, &r.pb);
    return r;
  };
  std::vector<Answer> serial(poses.size());
  {
    CollisionScratch scratch;
    for (std::size_t i = 0; i < poses.size(); ++i) serial[i] = evaluate(i, scratch);
  }
  // Every thread walks all poses (from a different start) several times, so the same trees
  // are read concurrently for the whole run.
  constexpr int kThreads = 4;
  std::vector<std::vector<Answer>> parallel(kThreads, std::vector<Answer>(poses.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      CollisionScratch scratch;
      for (int round = 0; round < 5; ++round)
        for (std::size_t k = 0; k < poses.size(); ++k) {
          const std::size_t i = (k + static_cast<std::size_t>(t) * 150) % poses.size();
          parallel[static_cast<std::size_t>(t)][i] = evaluate(i, scratch);
        }
    });
  for (auto& th : threads) th.join();

  int collisions = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    collisions += serial[i].collides;
    for (int t = 0; t < kThreads; ++t) {
      const Answer& p = parallel[static_cast<std::size_t>(t)][i];
      ASSERT_EQ(p.collides, serial[i].collides) << "thread " << t << " pose " << i;
      ASSERT_EQ(p.distance, serial[i].distance) << "thread " << t << " pose " << i;
      ASSERT_EQ(p.pa, serial[i].pa) << "thread " << t << " pose " << i;
      ASSERT_EQ(p.pb, serial[i].pb) << "thread " << t << " pose " << i;
    }
  }
  EXPECT_GT(collisions, 50);
  EXPECT_LT(collisions, 550);
}

TEST(MeshCollision, MovedMeshStillAnswers) {
  CollisionMesh a(unitCube());
  CollisionMesh moved(std::move(a));
  CollisionMesh b(unitCube());
  EXPECT_TRUE(meshesCollide(moved, Eigen::Isometry3d::Identity(), b, alongX(0.9)));
  a = std::move(b);
  EXPECT_TRUE(meshesCollide(moved, Eigen::Isometry3d::Identity(), a, alongX(0.9)));
  CollisionScratch s1;
  CollisionScratch s2(std::move(s1));
  EXPECT_FALSE(meshesCollide(moved, Eigen::Isometry3d::Identity(), a, alongX(1.1), s2));
}

TEST(MeshCollision, RejectsEmptyMesh) {
  TriangleMesh empty;
  empty.vertices = {{0, 0, 0}};
  try {
    CollisionMesh m(empty);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos) << e.what();
  }
}

TEST(MeshCollision, RejectsOutOfRangeAndNegativeIndices) {
  TriangleMesh m = unitCube();
  m.triangles[5][2] = 8;
  try {
    CollisionMesh c(m);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("triangle 5"), std::string::npos) << what;
    EXPECT_NE(what.find("vertex 8"), std::string::npos) << what;
  }
  m.triangles[5][2] = -1;
  EXPECT_THROW(CollisionMesh{m}, InvalidArgument);
}

TEST(MeshCollision, RejectsNonFiniteVertices) {
  TriangleMesh m = unitCube();
  m.vertices[3].y() = std::nan("");
  EXPECT_THROW(CollisionMesh{m}, InvalidArgument);
}

}  // namespace
}  // namespace evograsp
