// Contact patches stay within the material they stand for: on a solid box each patch is as thick
// as asked, and on a box with walls thinner than that no patch pokes out of the far side of its
// wall (into the cavity, or out through the outer face).
#include "core/physics/ContactPatches.h"

#include <gtest/gtest.h>

#include "core/grasp/MinNormPoint.h"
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

// An L-shaped prism 20 mm high: the L of (0,0) (40,0) (40,10) (10,10) (10,40) (0,40), whose
// corner at (10,10) is a hollow (a reflex edge).
TriangleMesh lPrism() {
  const double xy[6][2] = {{0, 0}, {40, 0}, {40, 10}, {10, 10}, {10, 40}, {0, 40}};
  TriangleMesh m;
  for (double z : {0.0, 20.0})
    for (const auto& p : xy) m.vertices.emplace_back(p[0], p[1], z);
  for (int i = 0; i < 6; ++i) {  // sides, facing out
    const int j = (i + 1) % 6;
    m.triangles.emplace_back(i, j, 6 + j);
    m.triangles.emplace_back(i, 6 + j, 6 + i);
  }
  // Caps as two rectangles, (0,0)-(40,10) and (0,10)-(10,40), down and up.
  const Eigen::Vector3d corners[2][4] = {{{0, 0, 0}, {40, 0, 0}, {40, 10, 0}, {0, 10, 0}},
                                         {{0, 10, 0}, {10, 10, 0}, {10, 40, 0}, {0, 40, 0}}};
  for (const auto& rect : corners)
    for (double z : {0.0, 20.0}) {
      const int base = static_cast<int>(m.vertices.size());
      for (const auto& c : rect) m.vertices.push_back(c + Eigen::Vector3d(0, 0, z));
      if (z == 0)
        m.triangles.emplace_back(base, base + 2, base + 1),
            m.triangles.emplace_back(base, base + 3, base + 2);
      else
        m.triangles.emplace_back(base, base + 1, base + 2),
            m.triangles.emplace_back(base, base + 2, base + 3);
    }
  return m;
}

// Whether q lies in some patch's convex hull.
bool someHullHolds(const std::vector<std::vector<Eigen::Vector3d>>& patches,
                   const Eigen::Vector3d& q) {
  for (const auto& patch : patches) {
    std::vector<Eigen::Vector3d> shifted;
    for (const Eigen::Vector3d& p : patch) shifted.push_back(p - q);
    if (minNormPoint<3>(shifted).status == MinNormStatus::OriginInside) return true;
  }
  return false;
}

TEST(ContactPatches, ABulgeLimitKeepsHullsOutOfAHollow) {
  // In the air of the hollow, 2 mm from both faces that meet at the reflex edge.
  const Eigen::Vector3d air(12, 12, 10);
  EXPECT_TRUE(someHullHolds(contactPatches(lPrism(), 24.0, 1.0), air));
  EXPECT_FALSE(someHullHolds(contactPatches(lPrism(), 24.0, 1.0, 0.5), air));
  // On a convex surface the limit changes nothing.
  const TriangleMesh box = test::boxMesh(Eigen::Vector3d::Constant(40));
  EXPECT_EQ(contactPatches(box, 16.0, 2.0, 0.5).size(), contactPatches(box, 16.0, 2.0).size());
}

}  // namespace
}  // namespace evograsp
