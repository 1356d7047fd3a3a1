#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

namespace evograsp {

// An indexed triangle mesh in its own frame, millimetres. Value type: cheap to move, copied
// only when a model is built.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3i> triangles;  // vertex indices, counter-clockwise seen from outside

  std::size_t triangleCount() const { return triangles.size(); }
  bool empty() const { return triangles.empty(); }

  const Eigen::Vector3d& corner(std::size_t triangle, int k) const {
    return vertices[static_cast<std::size_t>(triangles[triangle][k])];
  }
};

struct Aabb {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  bool valid() const { return (min.array() <= max.array()).all(); }
  Eigen::Vector3d size() const {
    return valid() ? Eigen::Vector3d(max - min) : Eigen::Vector3d::Zero();
  }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  void extend(const Eigen::Vector3d& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
};

// Below this sine of its smallest angle a triangle counts as a segment: its computed normal is
// then mostly rounding noise, so separating axes built from it cannot be trusted. Exact
// triangle tests treat such triangles apart; meshes keep the flag per triangle, computed in
// their own frame, so that a test does not recompute it for every pair it meets.
inline bool isNearlyDegenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  constexpr double kDegenerateSine = 1e-10;
  const Eigen::Vector3d ab = b - a, ac = c - a;
  const double scale = std::max({ab.squaredNorm(), ac.squaredNorm(), (c - b).squaredNorm()});
  return ab.cross(ac).squaredNorm() <= kDegenerateSine * kDegenerateSine * scale * scale;
}

// Axis-aligned bounds of the vertices actually used by triangles.
Aabb boundingBox(const TriangleMesh& mesh);

// Applies X to every vertex (X maps mesh coordinates to the new frame).
void transformMesh(TriangleMesh& mesh, const Eigen::Isometry3d& X);

// Appends `other` to `mesh`, re-indexing its triangles.
void appendMesh(TriangleMesh& mesh, const TriangleMesh& other);

// Area-weighted centroid of the triangles (GraspIt!'s default centre of gravity for a body).
Eigen::Vector3d surfaceCentroid(const TriangleMesh& mesh);

// Largest distance from `center` to any vertex (GraspIt!'s maxRadius, used to scale torques).
double maxRadius(const TriangleMesh& mesh, const Eigen::Vector3d& center);

// Watertightness report: edges used by exactly one triangle (open), by more than two
// (non-manifold), and triangles of (near) zero area.
struct MeshTopologyReport {
  std::size_t open_edges = 0;
  std::size_t non_manifold_edges = 0;
  std::size_t degenerate_triangles = 0;
  bool watertight() const { return open_edges == 0 && non_manifold_edges == 0; }
};
MeshTopologyReport checkTopology(const TriangleMesh& mesh, double weld_tolerance_mm = 1e-6);

// Signed volume by the divergence theorem: positive for outward-facing triangles.
double signedVolume(const TriangleMesh& mesh);

}  // namespace evograsp
