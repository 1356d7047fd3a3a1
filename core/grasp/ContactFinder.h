#pragma once

#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/grasp/GraspContact.h"
#include "core/model/Material.h"

namespace evograsp {

struct ContactFinderOptions {
  double threshold_mm = 0.2;  // GraspIt!'s Contact::THRESHOLD
  double duplicate_mm = 3.0;  // a candidate this close on both bodies to a closer one goes
  // Gaps closer than this count as equal: a flat face resting on a flat face keeps the outline
  // of its patch instead of the one candidate that rounding makes closest.
  double equal_gap_mm = 0.01;
  double same_normal_dot = 1 - 1e-3;  // normals this parallel form one contact patch
  // A patch point this close to the line through its outline neighbours is not a corner: points
  // along a link edge resting on a faceted curved surface are collinear but for the facets.
  double outline_tolerance_mm = 0.05;
  // Soft fingers where a body is elastic (the HumanHand's rubber tips); off reproduces
  // GraspIt!'s quality settings of autograsp_quality.json (point contacts everywhere).
  bool soft_fingers = true;
};

// The contacts of a placed hand with the object, as GraspIt! finds them: every pair of
// features (link triangle, object triangle) closer than the threshold yields a candidate, with
// the normal along the line joining the two closest points (the object's face normal when they
// coincide), pointing into the object; a candidate within 3 mm on both bodies of a closer one is
// dropped; candidates of one link sharing a normal are reduced to the corners of their
// convex hull. Friction from the two materials. Normals are oriented with the object's mesh
// orientation, corrected when the mesh is inside out (GraspProblem::objectInverted).
std::vector<GraspContact> findContacts(const GraspProblem& problem, const Eigen::Isometry3d& X_OH,
                                       const std::vector<Eigen::Isometry3d>& X_HL,
                                       const ContactFinderOptions& options,
                                       const FrictionTable& friction = {});

// Exact closest points between two triangles; returns the distance.
double closestPointsTriangles(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                              const Eigen::Vector3d& a2, const Eigen::Vector3d& b0,
                              const Eigen::Vector3d& b1, const Eigen::Vector3d& b2,
                              Eigen::Vector3d& on_a, Eigen::Vector3d& on_b);

}  // namespace evograsp
