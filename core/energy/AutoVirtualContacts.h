#pragma once

#include <vector>

#include "core/model/HandModel.h"

namespace evograsp {

struct AutoContactOptions {
  // A triangle faces the closing motion when its outward normal is within this angle of the
  // motion at its centre (the approach direction for the palm).
  double max_angle_rad = 0.5236;  // 30°
  // About one contact per this much extent of a link's facing surface, within the limits below.
  double spacing_mm = 25.0;
  int max_per_finger_link = 3;
  int max_per_palm = 4;
  // Links closing by less than this (mm per rad of every DOF's closing step) count as not
  // closing, like the Barrett knuckles that only the spread moves.
  double min_speed_mm = 1e-6;
};

// Virtual contacts made from the link geometry, for hands whose file gives none: on each link,
// the surface that faces the way the link moves when the hand closes (every DOF towards the end
// its defaultVelocity points to, from the DOFs' default values; for the palm, the approach
// direction) is split into a few patches (k-means on the triangle centres, seeded by farthest
// points), and each patch gets a contact at the facing triangle centre nearest its area-weighted
// centre, with the patch's mean outward normal. Each contact is a point contact with 8 friction
// edges and the static friction of the link's material with wood (GraspIt!'s default body
// material): the object is not known at load time. Deterministic. Throws InvalidArgument, naming
// the hand file, when no link has a facing surface.
std::vector<VirtualContact> generateVirtualContacts(const HandModel& hand,
                                                    const AutoContactOptions& options = {});

}  // namespace evograsp
