#pragma once

#include <Eigen/Core>

#include <string>

#include "core/geometry/TriangleMesh.h"
#include "core/io/MeshWriter.h"

namespace evograsp::test {

// Axis-aligned box [lo, hi], 12 outward-facing triangles.
inline TriangleMesh boxMesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                            (i & 4) ? hi.z() : lo.z());
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  return m;
}

// The same box centred at the origin.
inline TriangleMesh boxMesh(const Eigen::Vector3d& size) {
  return boxMesh(-0.5 * size, 0.5 * size);
}

// That box as OFF text, for tests that load it from a file as a user's object would be.
inline std::string boxOff(const Eigen::Vector3d& size) {
  return io::offText(boxMesh(size));
}

}  // namespace evograsp::test
