#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "core/geometry/TriangleMesh.h"

namespace evograsp::io {

// Turns a mesh file's vertex list and faces into a TriangleMesh the way assimp's Triangulate +
// JoinIdenticalVertices did for position-only meshes, so that OFF and PLY files read through
// our own parsers give the very mesh they gave through assimp: the vertices that faces use,
// in file order, bit-identical positions merged into the first; polygons split into triangles
// (a quad from its reflex corner, up to 64 corners by ear clipping, larger ones as a fan);
// faces that collapse (two corners at one position) dropped.
class PolygonMeshBuilder {
 public:
  explicit PolygonMeshBuilder(std::vector<Eigen::Vector3d> positions);

  // A face of `count` corners; every index must name one of the positions (the parsers check
  // them against the file's vertex count). Faces of 1 or 2 corners carry no surface.
  void addPolygon(const int* corners, std::size_t count);
  TriangleMesh take();

 private:
  std::vector<Eigen::Vector3d> positions_;
  std::vector<bool> used_;
  std::vector<Eigen::Vector3i> triangles_;  // indices into positions_
  std::vector<std::size_t> ears_;           // scratch for clipEars
};

}  // namespace evograsp::io
