#include "core/energy/AutoVirtualContacts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Errors.h"
#include "core/kinematics/HandState.h"
#include "core/model/Material.h"

namespace evograsp {

namespace {

constexpr double kProbeStepRad = 1e-4;  // also mm for prismatic DOFs
constexpr int kKMeansRounds = 16;

struct Facing {
  Eigen::Vector3d centre;  // link frame
  Eigen::Vector3d normal;  // outward unit normal, link frame
  double area;
};

// Postures before and after a small closing step of every DOF, from the default values.
std::pair<Eigen::VectorXd, Eigen::VectorXd> closingStep(const HandModel& hand) {
  Eigen::VectorXd from(hand.dofCount()), to(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i) {
    const Dof& dof = hand.dofs[static_cast<std::size_t>(i)];
    const double v = dof.default_velocity;
    const double s = v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
    double a = std::clamp(dof.default_value, dof.min, dof.max);
    // At the end the DOF closes towards, step back from it instead.
    if (std::clamp(a + s * kProbeStepRad, dof.min, dof.max) == a)
      a = std::clamp(a - s * kProbeStepRad, dof.min, dof.max);
    from[i] = a;
    to[i] = std::clamp(a + s * kProbeStepRad, dof.min, dof.max);
  }
  return {from, to};
}

// The link's triangles facing `motion(centre)` (link frame), outward as the mesh's winding says
// (flipped for a mesh of negative volume).
template <typename Motion>
std::vector<Facing> facingTriangles(const TriangleMesh& mesh, Motion&& motion, double min_cos,
                                    double min_speed) {
  const double orientation = signedVolume(mesh) < 0 ? -1.0 : 1.0;
  std::vector<Facing> facing;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3d& a = mesh.corner(t, 0);
    const Eigen::Vector3d& b = mesh.corner(t, 1);
    const Eigen::Vector3d& c = mesh.corner(t, 2);
    const Eigen::Vector3d cross = orientation * (b - a).cross(c - a);
    const double twice_area = cross.norm();
    if (!(twice_area > 0.0)) continue;
    const Eigen::Vector3d centre = (a + b + c) / 3.0;
    const Eigen::Vector3d v = motion(centre);
    const double speed = v.norm();
    if (!(speed > min_speed)) continue;
    const Eigen::Vector3d n = cross / twice_area;
    if (n.dot(v) / speed >= min_cos) facing.push_back({centre, n, 0.5 * twice_area});
  }
  return facing;
}

// Up to `k` patches of the facing triangles: their contact points and normals.
void addPatchContacts(const std::vector<Facing>& facing, int link, int k, double mu,
                      std::vector<VirtualContact>& out) {
  const std::size_t n = facing.size();
  std::vector<Eigen::Vector3d> centres;
  // Farthest-point seeds from the triangle nearest the area-weighted centre.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const Facing& f : facing) mean += f.area * f.centre, total += f.area;
  mean /= total;
  std::size_t first = 0;
  for (std::size_t i = 1; i < n; ++i)
    if ((facing[i].centre - mean).squaredNorm() < (facing[first].centre - mean).squaredNorm())
      first = i;
  centres.push_back(facing[first].centre);
  while (static_cast<int>(centres.size()) < k) {
    std::size_t far = 0;
    double far_d2 = -1.0;
    for (std::size_t i = 0; i < n; ++i) {
      double d2 = std::numeric_limits<double>::infinity();
      for (const auto& c : centres) d2 = std::min(d2, (facing[i].centre - c).squaredNorm());
      if (d2 > far_d2) far_d2 = d2, far = i;
    }
    if (far_d2 <= 0.0) break;
    centres.push_back(facing[far].centre);
  }
  std::vector<std::size_t> owner(n, 0);
  for (int round = 0; round < kKMeansRounds; ++round) {
    for (std::size_t i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t c = 0; c < centres.size(); ++c) {
        const double d2 = (facing[i].centre - centres[c]).squaredNorm();
        if (d2 < best) best = d2, owner[i] = c;
      }
    }
    for (std::size_t c = 0; c < centres.size(); ++c) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      double area = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        if (owner[i] == c) sum += facing[i].area * facing[i].centre, area += facing[i].area;
      if (area > 0.0) centres[c] = sum / area;
    }
  }
  for (std::size_t c = 0; c < centres.size(); ++c) {
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    std::size_t nearest = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (owner[i] != c) continue;
      normal += facing[i].area * facing[i].normal;
      if (nearest == n || (facing[i].centre - centres[c]).squaredNorm() <
                              (facing[nearest].centre - centres[c]).squaredNorm())
        nearest = i;
    }
    if (nearest == n || !(normal.norm() > 0.0)) continue;
    VirtualContact contact;
    contact.link = link;
    contact.p_L = facing[nearest].centre;
    contact.n_L = normal.normalized();
    contact.R_LC = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), contact.n_L);
    contact.mu = mu;
    // GraspIt!'s point contact with friction: the 8 edges of the linearised cone.
    for (int e = 0; e < 8; ++e) {
      const double angle = e * M_PI / 4.0;
      Vector6d edge = Vector6d::Zero();
      edge[0] = std::cos(angle);
      edge[1] = std::sin(angle);
      contact.friction_edges.push_back(edge);
    }
    out.push_back(std::move(contact));
  }
}

double extent(const std::vector<Facing>& facing) {
  Eigen::Vector3d lo = facing.front().centre, hi = lo;
  for (const Facing& f : facing) lo = lo.cwiseMin(f.centre), hi = hi.cwiseMax(f.centre);
  return (hi - lo).norm();
}

}  // namespace

std::vector<VirtualContact> generateVirtualContacts(const HandModel& hand,
                                                    const AutoContactOptions& options) {
  const FrictionTable friction;
  const double min_cos = std::cos(options.max_angle_rad);
  const auto [from, to] = closingStep(hand);
  HandState before(hand), after(hand);
  setDofValues(hand, from, before);
  setDofValues(hand, to, after);

  std::vector<VirtualContact> contacts;
  for (int l = 0; l < hand.linkCount(); ++l) {
    const Link& link = hand.links[static_cast<std::size_t>(l)];
    const bool palm = link.chain < 0;
    const Eigen::Isometry3d& X0 = before.X_HL[static_cast<std::size_t>(l)];
    const Eigen::Isometry3d& X1 = after.X_HL[static_cast<std::size_t>(l)];
    // The palm meets the object by the hand's approach; a finger link by its closing motion,
    // as seen in its own frame.
    const Eigen::Vector3d approach_L = X0.linear().transpose() * hand.approachDirection();
    const auto motion = [&](const Eigen::Vector3d& p_L) -> Eigen::Vector3d {
      if (palm) return approach_L;
      return X0.linear().transpose() * (X1 * p_L - X0 * p_L) / kProbeStepRad;
    };
    const std::vector<Facing> facing =
        facingTriangles(link.mesh, motion, min_cos, options.min_speed_mm);
    if (facing.empty()) continue;
    const int most = palm ? options.max_per_palm : options.max_per_finger_link;
    const int k = std::clamp(static_cast<int>(std::ceil(extent(facing) / options.spacing_mm)), 1,
                             std::max(1, most));
    const double mu = friction.knows(link.material.name)
                          ? friction.staticFriction(link.material.name, "wood")
                          : friction.staticFriction("wood", "wood");
    addPatchContacts(facing, l, k, mu, contacts);
  }
  if (contacts.empty())
    throw InvalidArgument(hand.source_file +
                          ": cannot generate virtual contacts: no link surface faces the "
                          "closing motion or the approach direction");
  return contacts;
}

}  // namespace evograsp
