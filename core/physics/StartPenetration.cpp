#include "core/physics/StartPenetration.h"

#include "core/geometry/ClosestPoint.h"
#include "core/geometry/TriangleSplit.h"
#include "core/kinematics/HandState.h"

namespace evograsp {

namespace {

// Points of the hand's surface this far apart, corners of its triangles split: a link's face
// or edge deep in the object has some inside, not only its corners.
constexpr double kSpacingMm = 4.0;

// Möller–Trumbore: does the ray p + t·d, t > 0, cross triangle (a, b, c)?
bool crosses(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a, h = d.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-14) return false;
  const Eigen::Vector3d s = p - a;
  const double u = s.dot(h) / det;
  if (u < 0 || u > 1) return false;
  const Eigen::Vector3d q = s.cross(e1);
  const double v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return false;
  return e2.dot(q) / det > 0;
}

bool inside(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  // An irrational-looking direction, so that the ray meets no edge or vertex exactly.
  const Eigen::Vector3d d = Eigen::Vector3d(0.3141, 0.2718, 0.9109).normalized();
  int crossings = 0;
  for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
    crossings += crosses(p, d, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
  return crossings % 2 == 1;
}

}  // namespace

double startPenetrationMm(const HandModel& hand, const ObjectModel& object,
                          const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& joint_values) {
  HandState state(hand);
  state.joint_values = joint_values;
  forwardKinematics(hand, state);
  const Aabb box = boundingBox(object.mesh);
  double deepest = 0.0;
  std::vector<Eigen::Vector3d> samples;
  for (int l = 0; l < hand.linkCount(); ++l) {
    const Eigen::Isometry3d X_OL = X_OH * state.X_HL[static_cast<std::size_t>(l)];
    const TriangleMesh& mesh = hand.links[static_cast<std::size_t>(l)].mesh;
    samples.clear();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
      appendSplitTriangle(X_OL * mesh.corner(t, 0), X_OL * mesh.corner(t, 1),
                          X_OL * mesh.corner(t, 2), kSpacingMm, samples);
    for (const Eigen::Vector3d& p : samples) {
      if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) continue;
      if (!inside(object.mesh, p)) continue;
      deepest = std::max(deepest, closestPointBruteForce(object.mesh, p).distance);
    }
  }
  return deepest;
}

}  // namespace evograsp
