#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/model/EigenGraspBasis.h"

namespace evograsp {

struct HandModel;

// One gene of the chromosome: its search interval and whether it wraps around (phi does).
struct VariableRange {
  std::string name;
  double min = 0.0;
  double max = 0.0;
  bool circular = false;

  double width() const { return max - min; }
};

// GraspIt!'s SPACE_AXIS_ANGLE + POSE_EIGEN search space, laid out in the thesis's chromosome
// order (eq. 3.1): ⟨Tx, Ty, Tz, θ, φ, α, EG 0 … EG b−1⟩. GraspIt! itself lists the amplitudes
// first; toGraspItOrder/fromGraspItOrder convert so that the two orders never get mixed silently.
//
// The six position genes give the pose of the hand's approach frame in the object frame; the
// palm follows by removing X_HA. The space copies everything it needs from the hand (approach
// frame, eigengrasp basis, DOF limits), so it stays valid after the HandModel is gone and can be
// shared by value between threads. Only the ranges can change after construction.
class SearchSpace {
 public:
  enum Variable : int { kTx = 0, kTy, kTz, kTheta, kPhi, kAlpha, kFirstAmplitude };
  static constexpr int kPositionCount = 6;

  // The thesis's Table 2.1 / GraspIt!'s dialog defaults for this hand. Throws InvalidArgument when
  // the hand's eigengrasp basis does not fit its DOFs. A hand without eigengrasps gets one
  // amplitude per DOF, as GraspIt! does when no eigengrasp file is given.
  static SearchSpace forHand(const HandModel& hand);

  // For callers that have the pieces without a HandModel (tests, tools); same validation.
  SearchSpace(const Eigen::Isometry3d& X_HA, EigenGraspBasis basis, Eigen::VectorXd dof_min,
              Eigen::VectorXd dof_max);

  int size() const { return static_cast<int>(ranges_.size()); }
  int amplitudeCount() const { return basis_.count(); }
  int dofCount() const { return static_cast<int>(dof_min_.size()); }

  const VariableRange& range(int i) const;
  const std::vector<VariableRange>& ranges() const { return ranges_; }
  // Index of the variable called `name` ("Tz", "phi", "EG 3"), or -1.
  int indexOf(const std::string& name) const;
  // Throws InvalidArgument naming the variable unless both bounds are finite and min < max.
  void setRange(int i, double min, double max);

  const Eigen::Isometry3d& X_HA() const { return X_HA_; }
  const EigenGraspBasis& basis() const { return basis_; }
  const Eigen::VectorXd& dofMin() const { return dof_min_; }
  const Eigen::VectorXd& dofMax() const { return dof_max_; }

  // `state` has size() entries in thesis order. The evaluation hot path: no allocation.
  // Approach frame in the object frame: T(Tx,Ty,Tz)·Rot(α, u(θ,φ)).
  Eigen::Isometry3d approachPose(const double* state) const;
  // Palm (hand frame) in the object frame: approachPose(state)·X_HA⁻¹.
  Eigen::Isometry3d handPose(const double* state) const;
  // DOF values: origin + scale ⊙ (Eᵀ·a), each clamped to its limits. `dofs` has dofCount() entries.
  void dofValues(const double* state, Eigen::Ref<Eigen::VectorXd> dofs) const;

  // The range of each DOF while the amplitudes range over the box [amplitude_lo, amplitude_hi]
  // (amplitudeCount() entries each, lo <= hi): the linear map's interval, then clamped, which is
  // exact because clamping is monotone. Widened by a few rounding errors so that dofValues of
  // every amplitude vector in the box lies inside. `lo` and `hi` have dofCount() entries.
  void dofBounds(const double* amplitude_lo, const double* amplitude_hi,
                 Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const;

  // The inverse of handPose + dofValues, for display and for the CLI. α comes out in [0, π],
  // φ in [−π, π] and θ in [0, π]; the amplitudes are the least-squares projection of `dofs`, so
  // a posture outside the eigengrasp subspace (or one that was clamped) is only approximated.
  // Position genes are not clipped to their ranges: checkState() tells whether they fit.
  // Throws InvalidArgument when dofs has the wrong size.
  void stateFromPose(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                     double* state_out) const;

  // Empty when `state` holds n == size() finite values inside their ranges; otherwise a message
  // naming the first offending variable, ready to print.
  std::string checkState(const double* state, int n) const;

  // GraspIt!'s best-list distance: max(‖t1 − t2‖ / max_radius, 0.5·angle(R1·R2⁻¹)/π) over the
  // approach-frame poses; the posture is ignored. max_radius ≤ 0 (or not finite) means the
  // target is not a graspable body, for which GraspIt! divides by 200 mm instead.
  double stateDistance(const double* a, const double* b, double max_radius) const;

  // Reorders between the thesis layout and GraspIt!'s ⟨EG 0 … EG b−1, Tx, Ty, Tz, θ, φ, α⟩ (as in
  // sa_runs.json's search_variables). Both buffers have size() entries and must not overlap.
  void toGraspItOrder(const double* state, double* graspit_out) const;
  void fromGraspItOrder(const double* graspit, double* state_out) const;

 private:
  Eigen::Isometry3d X_HA_;
  Eigen::Isometry3d X_AH_;  // X_HA⁻¹, kept so handPose does not invert per call
  EigenGraspBasis basis_;
  Eigen::VectorXd dof_min_;
  Eigen::VectorXd dof_max_;
  std::vector<VariableRange> ranges_;
};

}  // namespace evograsp
