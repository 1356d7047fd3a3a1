#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/collision/HandCollisionModel.h"
#include "core/collision/MeshCollision.h"
#include "core/energy/ContactEnergy.h"

namespace evograsp {

// One thread's working memory for live contacts: per link, the triangle pair that was closest
// at the previous evaluation (it bounds the next search, since successive states of a thread are
// mostly near each other), and the tree walk's stack.
struct LiveContactScratch {
  explicit LiveContactScratch(int link_count) : witness(static_cast<std::size_t>(link_count)) {}
  std::vector<TrianglePair> witness;
  CollisionScratch walk;
};

// A live contact of one link, for reports and tests.
struct LiveContact {
  int link = 0;
  ContactTerm term;  // point_O on the link, closest_O on the object, normal_O from one to the other
};

// GraspIt!'s CONTACT_LIVE energy (graspit-notes 4.5, 5.2): every link, the palm included, gets one
// contact at its point closest to the object, with its normal pointing from the link to the
// object, and the contact energy's formula ‖δ‖ + 50 (1 − n·δ̂) is averaged over them. The
// alignment term is 0 apart from rounding, except for a link touching the object (δ = 0), which
// contributes 50 as a preset contact on the surface does. Closest points are exact (the
// triangle soups' minimum distance). X_OH: hand in the object frame; X_HL: link poses in the
// hand frame. Allocation-free.
double liveContactEnergy(const HandCollisionModel& collision, const Eigen::Isometry3d& X_OH,
                         const std::vector<Eigen::Isometry3d>& X_HL, LiveContactScratch& scratch);

// The contacts behind liveContactEnergy, one per link in link order; the energy is the mean of
// their terms' energies.
std::vector<LiveContact> liveContacts(const HandCollisionModel& collision,
                                      const Eigen::Isometry3d& X_OH,
                                      const std::vector<Eigen::Isometry3d>& X_HL,
                                      LiveContactScratch& scratch);

}  // namespace evograsp
