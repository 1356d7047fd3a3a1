// The link gap bound used to size closing and approach steps: never above the exact distance
// (FCL between the two meshes), and tight enough to be worth its cost.
#include "core/collision/LinkGapBound.h"

#include <gtest/gtest.h>

#include <random>

#include "core/collision/MeshCollision.h"
#include "support/TestMeshes.h"

namespace evograsp {
namespace {

TEST(LinkGapBound, NeverExceedsTheExactDistanceAndIsTightFarAway) {
  // A finger-sized link (60 × 16 × 12 mm) around a 80 mm box object, in random poses.
  const TriangleMesh link = test::boxMesh(Eigen::Vector3d(-60, -8, -6), Eigen::Vector3d(0, 8, 6));
  const TriangleMesh object =
      test::boxMesh(Eigen::Vector3d(-40, -40, -40), Eigen::Vector3d(40, 40, 40));
  const MeshDistanceField field(object);
  const LinkGapBound bound(link);
  const CollisionMesh link_mesh(link), object_mesh(object);

  std::mt19937 rng(17);
  std::uniform_real_distribution<double> pos(-140, 140), unit(-1, 1);
  int compared = 0, touching = 0;
  double worst_gap = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng))
                     .normalized()
                     .toRotationMatrix();
    X.translation() = Eigen::Vector3d(pos(rng), pos(rng), pos(rng));
    const double exact = meshDistance(link_mesh, X, object_mesh, Eigen::Isometry3d::Identity());
    const double b = bound.lowerBound(X, field, 1e9);
    ASSERT_LE(b, exact + 1e-9) << "trial " << trial;
    ASSERT_GE(b, 0.0);
    if (exact < 1e-9) {
      ++touching;
      EXPECT_EQ(b, 0.0);
      continue;
    }
    ++compared;
    worst_gap = std::max(worst_gap, exact - b);
    // `enough` stops the refinement: the answer is then at least min(enough, exact) − slack.
    const double capped = bound.lowerBound(X, field, 0.5 * exact);
    EXPECT_LE(capped, exact + 1e-9);
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(touching, 5);
  // Leaf spheres of triangles split to 6 mm edges: the bound is within a few mm of the truth.
  EXPECT_LT(worst_gap, 6.0);
}

}  // namespace
}  // namespace evograsp
