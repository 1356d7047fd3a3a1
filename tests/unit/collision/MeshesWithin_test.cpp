// meshesWithin, the threshold form of the distance used to prove self pairs apart: it must
// never say "apart" for meshes that come within the distance (that would let the planner skip a
// real collision), and should say "within" only when they do.
#include <gtest/gtest.h>

#include <random>

#include "core/collision/MeshCollision.h"
#include "core/io/HandLoader.h"
#include "core/io/ResourceLocator.h"
#include "support/TestMeshes.h"
#include "support/TestPaths.h"

namespace evograsp {
namespace {

Eigen::Isometry3d randomPose(std::mt19937_64& rng, double spread) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-spread, spread);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return X;
}

// Compares meshesWithin against FCL's exact distance at thresholds just below and above it.
void compareWithDistance(const TriangleMesh& a, const TriangleMesh& b, double spread, int poses,
                         std::uint64_t seed) {
  const CollisionMesh ma(a), mb(b);
  CollisionScratch scratch;
  std::mt19937_64 rng(seed);
  int apart = 0, touching = 0;
  for (int i = 0; i < poses; ++i) {
    const Eigen::Isometry3d Xa = randomPose(rng, spread), Xb = randomPose(rng, spread);
    const double exact = meshDistance(ma, Xa, mb, Xb);
    if (exact < 1e-9) {
      ++touching;
      ASSERT_TRUE(meshesWithin(ma, Xa, mb, Xb, 0.0, scratch)) << "pose " << i;
      continue;
    }
    ++apart;
    for (double factor : {0.0, 0.5, 0.9, 0.999}) {
      // Below the distance: "apart" is the only right answer.
      ASSERT_FALSE(meshesWithin(ma, Xa, mb, Xb, factor * exact - 1e-7, scratch))
          << "pose " << i << ", distance " << exact << ", factor " << factor;
    }
    for (double factor : {1.001, 1.1, 2.0, 10.0})
      EXPECT_TRUE(meshesWithin(ma, Xa, mb, Xb, factor * exact + 1e-7, scratch))
          << "pose " << i << ", distance " << exact << ", factor " << factor;
  }
  EXPECT_GT(apart, poses / 5);
  EXPECT_GT(touching, poses / 20);
}

TEST(MeshesWithin, AgreesWithTheExactDistanceForBarrettLinks) {
  const HandModel hand = io::loadHand(io::ResourceLocator({test::resourceDir()}).hand("barrett"));
  // Palm against a distal link and two finger links against each other, at contact range.
  compareWithDistance(hand.links[0].mesh, hand.links[3].mesh, 60.0, 600, 1);
  compareWithDistance(hand.links[2].mesh, hand.links[6].mesh, 40.0, 600, 2);
}

TEST(MeshesWithin, AgreesWithTheExactDistanceForBoxesAndPlates) {
  const TriangleMesh cube = test::boxMesh(Eigen::Vector3d(20, 20, 20));
  const TriangleMesh plate = test::boxMesh(Eigen::Vector3d(40, 30, 0.5));
  compareWithDistance(cube, plate, 25.0, 800, 3);
  compareWithDistance(plate, plate, 20.0, 800, 4);
}

TEST(MeshesWithin, ZeroAreaTrianglesKeepTheirTrueDistance) {
  // A mesh of one needle triangle (three collinear corners) and one point triangle.
  TriangleMesh needle;
  needle.vertices = {{0, 0, 0}, {10, 0, 0}, {5, 0, 0}, {3, 3, 3}};
  needle.triangles = {{0, 1, 2}, {3, 3, 3}};
  const TriangleMesh cube = test::boxMesh(Eigen::Vector3d(10, 10, 10));
  compareWithDistance(needle, cube, 10.0, 800, 5);
}

}  // namespace
}  // namespace evograsp
