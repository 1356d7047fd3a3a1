#pragma once

#include <Eigen/Core>

namespace evograsp {

// How a contact transmits load. Both bodies rigid gives a point contact with Coulomb friction;
// an elastic body (one with a Young's modulus) gives a soft finger, which also resists torsion
// about the normal.
enum class ContactModel { PointWithFriction, SoftFinger };

// Torsional eccentricity e_τ (mm) to use for soft fingers when no contact-patch (mattress)
// model is available; GraspIt!'s preset virtual contacts store values of about 1.5–2.5 mm.
inline constexpr double kDefaultSoftFingerTorsionMm = 1.6;

// One contact on the grasped object, in the object frame O.
struct GraspContact {
  Eigen::Vector3d point_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_O = Eigen::Vector3d::UnitZ();  // unit, pointing INTO the object
  double mu = 0.0;                                      // static Coulomb coefficient
  ContactModel model = ContactModel::PointWithFriction;
  double torsion_mm = kDefaultSoftFingerTorsionMm;  // e_τ; used by soft fingers only
  int link = -1;                                    // hand link that makes the contact, -1 = none
};

}  // namespace evograsp
