#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/collision/SphereCover.h"
#include "core/kinematics/HandState.h"
#include "core/model/HandModel.h"

namespace evograsp {

// How far any point of each link can move relative to the palm while the DOFs range over a box
// [dof_lo, dof_hi] that holds the reference posture. `reference` holds that posture's joint
// values and link poses (setDofValues); `bounds_L[l]` is a sphere holding link l, in its frame.
// out[l] is 0 for the palm and for links whose joints do not move over the box.
//
// Why it holds. A link hangs on its chain's joints 0..k; joint j's value v_j changes by at most
// Δ_j = |ratio_j|·max(hi − q̄, q̄ − lo) of its DOF. Go from the reference posture to any posture
// of the box one joint at a time, the first joint first. While joint i moves, joints < i already
// have their final values and joints > i still have their reference values.
//  - Revolute: joint i turns everything after it about its axis (the z axis of the frame ahead of
//    it). A point's distance from that axis depends only on the joints after i — the turn itself
//    keeps it, and joints before i move the axis and the point together — so it is the point's
//    reference distance ρ, and the point travels an arc of at most ρ·Δ_i. Every point of the
//    link lies within r of the sphere's centre s, so ρ ≤ dist(s, axis_i) + r, both taken in the
//    reference posture.
//  - Prismatic: everything after it slides along the axis by at most Δ_i.
// Summing the steps, M = Σ_revolute (dist(s, axis_i) + r)·Δ_i + Σ_prismatic Δ_i. Two links then
// come no closer than their distance in the reference posture minus the sum of their bounds,
// anywhere in the box.
void linkMotionBounds(const HandModel& hand, const HandState& reference,
                      const std::vector<Sphere>& bounds_L,
                      const Eigen::Ref<const Eigen::VectorXd>& dof_lo,
                      const Eigen::Ref<const Eigen::VectorXd>& dof_hi, std::vector<double>& out);

}  // namespace evograsp
