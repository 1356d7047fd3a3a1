// Contact patches stay within the material they stand for: on a solid box each patch is as thick
// as asked, and on a box with walls thinner than that no patch pokes out of the far side of its
// wall (into the cavity, or out through the outer face).
#include "core/physics/ContactPatches.h"

#include <gtest/gtest.h>

#include "support/TestMeshes.h"

namespace evograsp {
namespace {

// A cube of side `size` with a cubic cavity, the walls `wall` thick; the cavity's faces face into
// it, as a hollow object's inner surface does.
TriangleMesh hollowCube(double size, double wall) {
  TriangleMesh m = test::boxMesh(Eigen::Vector3d::Constant(size));
  const TriangleMesh cavity = test::boxMesh(Eigen::Vector3d::Constant(size - 2 * wall));
  const int base = static_cast<int>(m.vertices.size());
  m.vertices.insert(m.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
  for (const Eigen::Vector3i& t : cavity.triangles)
    m.triangles.emplace_back(base + t[0], base + t[2], base + t[1]);
  return m;
}

// The extremes over all patch points of max(|x|, |y|, |z|): for a cube centred at the origin,
// how far out and how far in the patches reach.
std::pair<double, double> reach(const std::vector<std::vector<Eigen::Vector3d>>& patches) {
  double lo = 1e300, hi = 0;
  for (const auto& patch : patches)
    for (const Eigen::Vector3d& p : patch) {
      lo = std::min(lo, p.cwiseAbs().maxCoeff());
      hi = std::max(hi, p.cwiseAbs().maxCoeff());
    }
  return {lo, hi};
}

TEST(ContactPatches, ASolidBoxGetsPatchesOfTheFullThickness) {
  const auto patches = contactPatches(test::boxMesh(Eigen::Vector3d::Constant(40)), 16.0, 2.0);
  ASSERT_FALSE(patches.empty());
  const auto [lo, hi] = reach(patches);
  EXPECT_NEAR(hi, 20.0, 1e-9);        // the surface
  EXPECT_NEAR(lo, 20.0 - 2.0, 1e-9);  // two millimetres in, nowhere deeper
}

TEST(ContactPatches, ThinWallsKeepTheirPatchesInsideTheWall) {
  const double size = 40, wall = 0.6;
  const auto patches = contactPatches(hollowCube(size, wall), 16.0, 2.0);
  ASSERT_FALSE(patches.empty());
  const auto [lo, hi] = reach(patches);
  // A 2 mm patch on a 0.6 mm wall would reach 1.4 mm into the cavity from the outer face, and
  // 1.4 mm out of the cube from the cavity's face.
  EXPECT_LE(hi, 0.5 * size + 1e-9);
  EXPECT_GE(lo, 0.5 * size - wall - 1e-9);
  // Half the wall: the faces' patches reach its middle, no further.
  int in_the_middle = 0;
  for (const auto& patch : patches)
    for (const Eigen::Vector3d& p : patch)
      in_the_middle += std::abs(p.cwiseAbs().maxCoeff() - (0.5 * size - 0.5 * wall)) < 1e-6;
  EXPECT_GT(in_the_middle, 0);
}

}  // namespace
}  // namespace evograsp
