#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "core/geometry/MeshDistanceField.h"
#include "core/model/HandModel.h"

namespace evograsp {

// GraspIt!'s weight of the normal-alignment term: a 90° misalignment costs as much as 50 mm.
inline constexpr double kContactAlignmentWeight = 50.0;

// One virtual contact's share of the energy, for reports and tests.
struct ContactTerm {
  Eigen::Vector3d point_O;    // the contact, object frame
  Eigen::Vector3d normal_O;   // its outward normal, object frame
  Eigen::Vector3d closest_O;  // closest object surface point
  double distance = 0.0;      // ‖closest − point‖, mm
  double alignment = 0.0;     // n · δ̂ (0 when the distance is 0)
  double energy = 0.0;        // distance + 50 (1 − alignment)
};

// Q_pre: GraspIt!'s contact energy, the mean over the virtual contacts of
// ‖δ‖ + 50 (1 − n·δ/‖δ‖), δ = closest object point − contact point (unsigned, never signed by
// inside/outside). X_OH: hand in the object frame; X_HL: link poses in the hand frame. Throws
// InvalidArgument for a hand without virtual contacts (an energy of 0 would be a perfect
// score). Allocation-free.
double contactEnergy(const std::vector<VirtualContact>& contacts, const Eigen::Isometry3d& X_OH,
                     const std::vector<Eigen::Isometry3d>& X_HL, const MeshDistanceField& field);

// One term, with the same arithmetic as contactEnergy.
ContactTerm contactTerm(const Eigen::Vector3d& point_O, const Eigen::Vector3d& normal_O,
                        const Eigen::Vector3d& closest_O);

}  // namespace evograsp
