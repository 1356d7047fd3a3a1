#include "core/physics/StartPenetration.h"

#include <algorithm>

#include "core/geometry/ClosestPoint.h"
#include "core/geometry/RayTriangle.h"
#include "core/geometry/TriangleBins.h"
#include "core/geometry/TriangleSplit.h"
#include "core/kinematics/HandState.h"

namespace evograsp {

namespace {

// Points of the hand's surface this far apart, corners of its triangles split: a link's face
// or edge deep in the object has some inside, not only its corners.
constexpr double kSpacingMm = 4.0;

// Whether p is inside the closed mesh: the parity of the surface crossings of a ray from p nearly
// along +z (tilted so that it meets no edge of an axis-aligned mesh exactly), out to `top`, the
// mesh's highest z. The bins give the triangles of the ray's column only; each counts once.
bool inside(const TriangleBins& bins, const Eigen::Vector3d& p, double top,
            std::vector<int>& hits) {
  const Eigen::Vector3d d = Eigen::Vector3d(1.3e-4, 0.7e-4, 1.0).normalized();
  const Eigen::Vector3d end = p + (top - p.z() + 1.0) / d.z() * d;
  hits.clear();
  bins.forEachNear(p.cwiseMin(end), p.cwiseMax(end), [&](int t) {
    if (std::isfinite(
            rayTriangleHit(p, d, bins.corner(t, 0), bins.corner(t, 1), bins.corner(t, 2))))
      hits.push_back(t);
    return true;
  });
  std::sort(hits.begin(), hits.end());
  return (std::unique(hits.begin(), hits.end()) - hits.begin()) % 2 == 1;
}

}  // namespace

double startPenetrationMm(const HandModel& hand, const ObjectModel& object,
                          const TriangleBins& object_bins, const Eigen::Isometry3d& X_OH,
                          const Eigen::VectorXd& joint_values) {
  HandState state(hand);
  state.joint_values = joint_values;
  forwardKinematics(hand, state);
  const Aabb box = boundingBox(object.mesh);
  double deepest = 0.0;
  std::vector<Eigen::Vector3d> samples;
  std::vector<int> hits;
  for (int l = 0; l < hand.linkCount(); ++l) {
    const Eigen::Isometry3d X_OL = X_OH * state.X_HL[static_cast<std::size_t>(l)];
    const TriangleMesh& mesh = hand.links[static_cast<std::size_t>(l)].mesh;
    samples.clear();
    for (std::size_t t = 0; t < mesh.triangleCount(); ++t)
      appendSplitTriangle(X_OL * mesh.corner(t, 0), X_OL * mesh.corner(t, 1),
                          X_OL * mesh.corner(t, 2), kSpacingMm, samples);
    for (const Eigen::Vector3d& p : samples) {
      if ((p.array() < box.min.array()).any() || (p.array() > box.max.array()).any()) continue;
      if (!inside(object_bins, p, box.max.z(), hits)) continue;
      deepest = std::max(deepest, closestPointBruteForce(object.mesh, p).distance);
    }
  }
  return deepest;
}

}  // namespace evograsp
