#include "core/geometry/TriangleMesh.h"

#include <cmath>
#include <map>
#include <unordered_map>

namespace evograsp {

Aabb boundingBox(const TriangleMesh& mesh) {
  Aabb box;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) box.extend(mesh.corner(t, k));
  return box;
}

void transformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X) {
  for (auto& v : mesh.vertices) v = X * v;
}

void appendMesh(TriangleMesh& mesh, const TriangleMesh& other) {
  const int base = static_cast<int>(mesh.vertices.size());
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
  mesh.triangles.reserve(mesh.triangles.size() + other.triangles.size());
  for (const auto& t : other.triangles) mesh.triangles.push_back(t + Eigen::Vector3i::Constant(base));
}

Eigen::Vector3d surfaceCentroid(const TriangleMesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d& a = mesh.corner(t, 0);
    const Eigen::Vector3d& b = mesh.corner(t, 1);
    const Eigen::Vector3d& c = mesh.corner(t, 2);
    const double w = 0.5 * (b - a).cross(c - a).norm();
    sum += w * (a + b + c) / 3.0;
    area += w;
  }
  return area > 0.0 ? Eigen::Vector3d(sum / area) : Eigen::Vector3d::Zero();
}

double maxRadius(const TriangleMesh& mesh, const Eigen::Vector3d& center) {
  double r2 = 0.0;
  for (const auto& v : mesh.vertices) r2 = std::max(r2, (v - center).squaredNorm());
  return std::sqrt(r2);
}

namespace {

// Vertices closer than the tolerance are the same vertex: meshes read through Coin come as
// triangle soups, so topology needs welding first.
std::vector<int> weldVertices(const TriangleMesh& mesh, double tolerance) {
  struct Key {
    long long x, y, z;
    bool operator<(const Key& o) const {
      return std::tie(x, y, z) < std::tie(o.x, o.y, o.z);
    }
  };
  std::map<Key, int> index;
  std::vector<int> welded(mesh.vertices.size());
  const double inv = 1.0 / std::max(tolerance, 1e-12);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    const Key key{std::llround(v.x() * inv), std::llround(v.y() * inv), std::llround(v.z() * inv)};
    welded[i] = index.emplace(key, static_cast<int>(index.size())).first->second;
  }
  return welded;
}

}  // namespace

MeshTopologyReport checkTopology(const TriangleMesh& mesh, double weld_tolerance_mm) {
  MeshTopologyReport report;
  const std::vector<int> id = weldVertices(mesh, weld_tolerance_mm);
  std::map<std::pair<int, int>, int> edge_use;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    const int a = id[tri[0]], b = id[tri[1]], c = id[tri[2]];
    const Eigen::Vector3d& pa = mesh.corner(t, 0);
    const double area = 0.5 * (mesh.corner(t, 1) - pa).cross(mesh.corner(t, 2) - pa).norm();
    if (a == b || b == c || a == c || area < 1e-9) {
      ++report.degenerate_triangles;
      continue;
    }
    for (auto [u, v] : {std::pair{a, b}, std::pair{b, c}, std::pair{c, a}})
      ++edge_use[{std::min(u, v), std::max(u, v)}];
  }
  for (const auto& [edge, uses] : edge_use) {
    if (uses == 1) ++report.open_edges;
    if (uses > 2) ++report.non_manifold_edges;
  }
  return report;
}

double signedVolume(const TriangleMesh& mesh) {
  double six_v = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    six_v += mesh.corner(t, 0).dot(mesh.corner(t, 1).cross(mesh.corner(t, 2)));
  return six_v / 6.0;
}

}  // namespace evograsp
