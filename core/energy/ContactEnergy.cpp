#include "core/energy/ContactEnergy.h"

#include <algorithm>

#include "core/Errors.h"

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
  if (contacts.empty())
    throw InvalidArgument("contact energy: the hand has no virtual contacts (use live contacts)");
  // In batches, so that the distance field's cache misses for all contacts of a batch are in
  // flight together (see MeshDistanceField::prefetch); the arithmetic is the same per contact
  // and in the same order, so the sum is unchanged.
  constexpr std::size_t kBatch = 32;
  Eigen::Vector3d points[kBatch], normals[kBatch];
  double sum = 0.0;
  // Hand files list a link's contacts together: its pose is composed once per run of them.
  int posed_link = -1;
  Eigen::Isometry3d X_OL = Eigen::Isometry3d::Identity();
  for (std::size_t begin = 0; begin < contacts.size(); begin += kBatch) {
    const std::size_t count = std::min(kBatch, contacts.size() - begin);
    for (std::size_t i = 0; i < count; ++i) {
      const VirtualContact& c = contacts[begin + i];
      if (c.link != posed_link) {
        X_OL = X_OH * X_HL[static_cast<std::size_t>(c.link)];
        posed_link = c.link;
      }
      points[i] = X_OL * c.p_L;
      normals[i] = X_OL.linear() * c.n_L;
      field.prefetch(points[i], 0);
    }
    for (std::size_t i = 0; i < count; ++i) field.prefetch(points[i], 1);
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d& p = points[i];
      const Eigen::Vector3d delta = field.closest(p).point - p;
      const double distance = delta.norm();
      const double alignment = distance > 0.0 ? normals[i].dot(delta) / distance : 0.0;
      sum += distance + kContactAlignmentWeight * (1.0 - alignment);
    }
  }
  return sum / static_cast<double>(contacts.size());
}

}  // namespace evograsp
