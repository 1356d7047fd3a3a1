// The primitive meshes URDF collision shapes become: closed, facing outward, and of the volume
// their facets enclose (exact for the box and the faceted cylinder, bounded for the sphere).
#include "core/geometry/PrimitiveMeshes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/Errors.h"

namespace evograsp {
namespace {

void expectClosedAndOutward(const TriangleMesh& mesh) {
  const MeshTopologyReport topology = checkTopology(mesh);
  EXPECT_TRUE(topology.watertight());
  EXPECT_EQ(topology.open_edges, 0u);
  EXPECT_GT(signedVolume(mesh), 0.0);
}

TEST(PrimitiveMeshes, BoxIsClosedWithItsVolumeAndSize) {
  const TriangleMesh box = boxPrimitive({10, 20, 30});
  expectClosedAndOutward(box);
  EXPECT_NEAR(signedVolume(box), 6000.0, 1e-9);
  EXPECT_TRUE(boundingBox(box).max.isApprox(Eigen::Vector3d(5, 10, 15)));
}

TEST(PrimitiveMeshes, CylinderEnclosesItsPolygonPrism) {
  const int n = 24;
  const TriangleMesh c = cylinderPrimitive(5, 40, n);
  expectClosedAndOutward(c);
  const double polygon = 0.5 * n * 25.0 * std::sin(2 * M_PI / n);
  EXPECT_NEAR(signedVolume(c), polygon * 40, 1e-9);
  EXPECT_NEAR(boundingBox(c).max.z(), 20.0, 1e-12);
}

TEST(PrimitiveMeshes, SphereLiesOnItsSurfaceAndInsideItsBall) {
  const TriangleMesh s = spherePrimitive(10, 32);
  expectClosedAndOutward(s);
  for (const auto& v : s.vertices) EXPECT_NEAR(v.norm(), 10.0, 1e-12);
  const double ball = 4.0 / 3.0 * M_PI * 1000.0;
  EXPECT_LT(signedVolume(s), ball);
  EXPECT_GT(signedVolume(s), 0.97 * ball);
}

TEST(PrimitiveMeshes, BadSizesAreRefused) {
  EXPECT_THROW(boxPrimitive({1, 0, 1}), InvalidArgument);
  EXPECT_THROW(cylinderPrimitive(NAN, 1), InvalidArgument);
  EXPECT_THROW(spherePrimitive(-1), InvalidArgument);
  EXPECT_THROW(cylinderPrimitive(1, 1, 2), InvalidArgument);
}

}  // namespace
}  // namespace evograsp
