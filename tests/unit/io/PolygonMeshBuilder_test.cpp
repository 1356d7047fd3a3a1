// The builder behind the OFF and PLY parsers gives the mesh assimp gave for the same faces:
// used vertices in file order, identical positions merged, polygons split inside their outline.
#include "core/io/PolygonMeshBuilder.h"

#include <gtest/gtest.h>

#include <vector>

namespace evograsp::io {
namespace {

double signedArea(const TriangleMesh& mesh) {  // in the z = 0 plane, counter-clockwise positive
  double area = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d ab = mesh.vertices[t[1]] - mesh.vertices[t[0]];
    const Eigen::Vector3d ac = mesh.vertices[t[2]] - mesh.vertices[t[0]];
    area += 0.5 * ab.cross(ac).z();
  }
  return area;
}

// Every triangle turns the polygon's way and together they cover exactly its area: for a simple
// polygon that means they lie inside it, none across a concave notch.
void expectSplitInside(const std::vector<Eigen::Vector3d>& outline, double area) {
  PolygonMeshBuilder builder(outline);
  std::vector<int> corners;
  for (int k = 0; k < static_cast<int>(outline.size()); ++k) corners.push_back(k);
  builder.addPolygon(corners.data(), corners.size());
  const TriangleMesh mesh = builder.take();
  ASSERT_EQ(mesh.triangles.size(), outline.size() - 2);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d ab = mesh.vertices[t[1]] - mesh.vertices[t[0]];
    const Eigen::Vector3d ac = mesh.vertices[t[2]] - mesh.vertices[t[0]];
    EXPECT_GT(ab.cross(ac).z(), 0) << t.transpose();
  }
  EXPECT_NEAR(signedArea(mesh), area, 1e-12);
}

TEST(PolygonMeshBuilder, ConcavePolygonsAreSplitInsideTheirOutline) {
  // A pentagon notched at its last corner (a fan from corner 0 would cover the notch).
  expectSplitInside({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}}, 0.75);
  // An L of six corners, the reflex one last.
  expectSplitInside({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}}, 3.0);
  // A quad whose reflex corner is corner 2.
  expectSplitInside({{0, 0, 0}, {1, 0, 0}, {0.5, 0.2, 0}, {0, 1, 0}}, 0.35);
}

TEST(PolygonMeshBuilder, UsedVerticesInFileOrderWithDuplicatesMerged) {
  // Vertex 1 is unused and vertex 4 repeats vertex 2: assimp gave 4 vertices, file order.
  PolygonMeshBuilder builder({{0, 0, 0}, {9, 9, 9}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}});
  const int a[] = {5, 4, 3}, b[] = {0, 2, 3}, collapsed[] = {2, 4, 0};
  builder.addPolygon(a, 3);
  builder.addPolygon(b, 3);
  builder.addPolygon(collapsed, 3);  // corners 2 and 4 share a position: no surface
  const TriangleMesh mesh = builder.take();
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[0], Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(mesh.vertices[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh.vertices[2], Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(mesh.vertices[3], Eigen::Vector3d(0, 0, 1));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[0], Eigen::Vector3i(3, 1, 2));
  EXPECT_EQ(mesh.triangles[1], Eigen::Vector3i(0, 1, 2));
}

}  // namespace
}  // namespace evograsp::io
