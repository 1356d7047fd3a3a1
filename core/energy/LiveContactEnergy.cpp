#include "core/energy/LiveContactEnergy.h"

namespace evograsp {

namespace {
ContactTerm linkTerm(const HandCollisionModel& collision, int link, const Eigen::Isometry3d& X_OL,
                     LiveContactScratch& scratch) {
  const ClosestPair pair = meshClosestPair(collision.linkMesh(link), X_OL, collision.objectMesh(),
                                           Eigen::Isometry3d::Identity(), scratch.walk,
                                           &scratch.witness[static_cast<std::size_t>(link)]);
  // GraspIt!'s live normal is the direction from the link's point to the object's; like
  // Eigen's normalized(), a zero gap gives the zero vector.
  const Eigen::Vector3d gap = pair.p_W_on_b - pair.p_W_on_a;
  const double length = gap.norm();
  const Eigen::Vector3d normal = length > 0.0 ? Eigen::Vector3d(gap / length) : gap;
  return contactTerm(pair.p_W_on_a, normal, pair.p_W_on_b);
}
}  // namespace

double liveContactEnergy(const HandCollisionModel& collision, const Eigen::Isometry3d& X_OH,
                         const std::vector<Eigen::Isometry3d>& X_HL, LiveContactScratch& scratch) {
  const std::size_t links = X_HL.size();
  double sum = 0.0;
  for (std::size_t l = 0; l < links; ++l)
    sum += linkTerm(collision, static_cast<int>(l), X_OH * X_HL[l], scratch).energy;
  return sum / static_cast<double>(links);
}

std::vector<LiveContact> liveContacts(const HandCollisionModel& collision,
                                      const Eigen::Isometry3d& X_OH,
                                      const std::vector<Eigen::Isometry3d>& X_HL,
                                      LiveContactScratch& scratch) {
  std::vector<LiveContact> contacts;
  contacts.reserve(X_HL.size());
  for (std::size_t l = 0; l < X_HL.size(); ++l) {
    const int link = static_cast<int>(l);
    contacts.push_back({link, linkTerm(collision, link, X_OH * X_HL[l], scratch)});
  }
  return contacts;
}

}  // namespace evograsp
