#include "core/energy/ContactEnergy.h"

namespace evograsp {

ContactTerm contactTerm(const Eigen::Vector3d& point_O, const Eigen::Vector3d& normal_O,
                        const Eigen::Vector3d& closest_O) {
  ContactTerm t;
  t.point_O = point_O;
  t.normal_O = normal_O;
  t.closest_O = closest_O;
  const Eigen::Vector3d delta = closest_O - point_O;
  t.distance = delta.norm();
  // As in GraspIt! (Eigen's normalized() of a zero vector is zero): a contact exactly on the
  // surface scores 50, not 0.
  t.alignment = t.distance > 0.0 ? normal_O.dot(delta) / t.distance : 0.0;
  t.energy = t.distance + kContactAlignmentWeight * (1.0 - t.alignment);
  return t;
}

double contactEnergy(const std::vector<VirtualContact>& contacts, const Eigen::Isometry3d& X_OH,
                     const std::vector<Eigen::Isometry3d>& X_HL, const MeshDistanceField& field) {
  if (contacts.empty()) return 0.0;
  double sum = 0.0;
  for (const VirtualContact& c : contacts) {
    const Eigen::Isometry3d X_OL = X_OH * X_HL[static_cast<std::size_t>(c.link)];
    const Eigen::Vector3d p = X_OL * c.p_L;
    const Eigen::Vector3d n = X_OL.linear() * c.n_L;
    const Eigen::Vector3d delta = field.closest(p).point - p;
    const double distance = delta.norm();
    const double alignment = distance > 0.0 ? n.dot(delta) / distance : 0.0;
    sum += distance + kContactAlignmentWeight * (1.0 - alignment);
  }
  return sum / static_cast<double>(contacts.size());
}

}  // namespace evograsp
