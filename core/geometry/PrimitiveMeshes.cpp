#include "core/geometry/PrimitiveMeshes.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/Errors.h"

namespace evograsp {

namespace {

void requirePositive(double x, const char* what) {
  if (!(x > 0) || !std::isfinite(x))
    throw InvalidArgument(std::string("primitive shape: ") + what + " must be positive and finite");
}

// A closed surface of revolution about z: a pole at `north`, rings (z, radius) going south, a
// pole at `south`, `segments` vertices per ring.
TriangleMesh latheMesh(double north, const std::vector<std::pair<double, double>>& rings,
                       double south_z, int segments) {
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, north);
  for (const auto& [z, rho] : rings)
    for (int s = 0; s < segments; ++s) {
      const double phi = 2.0 * M_PI * s / segments;
      m.vertices.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
  m.vertices.emplace_back(0, 0, south_z);
  const int count = static_cast<int>(rings.size());
  const int south = static_cast<int>(m.vertices.size()) - 1;
  const auto at = [&](int r, int s) { return 1 + r * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) {
    m.triangles.emplace_back(0, at(0, s), at(0, s + 1));
    m.triangles.emplace_back(south, at(count - 1, s + 1), at(count - 1, s));
    for (int r = 0; r + 1 < count; ++r) {
      m.triangles.emplace_back(at(r, s), at(r + 1, s), at(r + 1, s + 1));
      m.triangles.emplace_back(at(r, s), at(r + 1, s + 1), at(r, s + 1));
    }
  }
  return m;
}

}  // namespace

TriangleMesh boxPrimitive(const Eigen::Vector3d& size) {
  for (int k = 0; k < 3; ++k) requirePositive(size[k], "a box side");
  TriangleMesh m;
  const Eigen::Vector3d h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z());
  // Two triangles per face, counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TriangleMesh cylinderPrimitive(double radius, double length, int segments) {
  requirePositive(radius, "a cylinder radius");
  requirePositive(length, "a cylinder length");
  if (segments < 3) throw InvalidArgument("primitive shape: a cylinder needs 3 or more segments");
  TriangleMesh m;
  const double h = 0.5 * length;
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * M_PI * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -h);
  m.vertices.emplace_back(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int a = 2 * i, b = 2 * ((i + 1) % segments);
    m.triangles.emplace_back(a, b, b + 1);
    m.triangles.emplace_back(a, b + 1, a + 1);
    m.triangles.emplace_back(bottom, b, a);
    m.triangles.emplace_back(bottom + 1, a + 1, b + 1);
  }
  return m;
}

TriangleMesh spherePrimitive(double radius, int segments) {
  requirePositive(radius, "a sphere radius");
  if (segments < 4) throw InvalidArgument("primitive shape: a sphere needs 4 or more segments");
  const int rings = segments / 2;
  std::vector<std::pair<double, double>> profile;  // (z, ring radius)
  for (int r = 1; r < rings; ++r) {
    const double theta = M_PI * r / rings;
    profile.emplace_back(radius * std::cos(theta), radius * std::sin(theta));
  }
  return latheMesh(radius, profile, -radius, segments);
}

TriangleMesh capsulePrimitive(double radius, double length, int segments) {
  requirePositive(radius, "a capsule radius");
  requirePositive(length, "a capsule length");
  if (segments < 4) throw InvalidArgument("primitive shape: a capsule needs 4 or more segments");
  // Rings from the north cap down to the south one, each cap's equator ring included once.
  const int quarter = std::max(1, segments / 4);
  std::vector<std::pair<double, double>> profile;
  for (int r = 1; r <= quarter; ++r) {
    const double theta = 0.5 * M_PI * r / quarter;
    profile.emplace_back(0.5 * length + radius * std::cos(theta), radius * std::sin(theta));
  }
  for (int r = 0; r < quarter; ++r) {
    const double theta = 0.5 * M_PI * r / quarter;
    profile.emplace_back(-0.5 * length - radius * std::sin(theta), radius * std::cos(theta));
  }
  return latheMesh(0.5 * length + radius, profile, -0.5 * length - radius, segments);
}

}  // namespace evograsp
