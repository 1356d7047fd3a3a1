#include "core/search/SearchSpace.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "core/Errors.h"
#include "core/model/HandModel.h"

namespace evograsp {

namespace {

constexpr double kPi = 3.14159265358979323846;
// GraspIt! divides the translation part of the best-list distance by this when the target is
// not a graspable body (it then has no maxRadius).
constexpr double kNonGraspableRadius = 200.0;
// Below this the rotation axis has no x–y component worth an atan2 (GraspIt!'s threshold).
constexpr double kAxisOnZ = 1.0e-7;

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

Eigen::Vector3d axisOf(double theta, double phi) {
  const double s = std::sin(theta);
  return {s * std::cos(phi), s * std::sin(phi), std::cos(theta)};
}

Eigen::Quaterniond rotationOf(const double* state) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(
      state[SearchSpace::kAlpha], axisOf(state[SearchSpace::kTheta], state[SearchSpace::kPhi])));
}

}  // namespace

SearchSpace SearchSpace::forHand(const HandModel& hand) {
  const Eigen::VectorXd dof_min = hand.dofMin();
  const Eigen::VectorXd dof_max = hand.dofMax();
  EigenGraspBasis basis =
      hand.eigengrasps.count() > 0 ? hand.eigengrasps : EigenGraspBasis::identity(dof_min, dof_max);
  return SearchSpace(hand.X_HA, std::move(basis), dof_min, dof_max);
}

SearchSpace::SearchSpace(const Eigen::Isometry3d& X_HA, EigenGraspBasis basis,
                         Eigen::VectorXd dof_min, Eigen::VectorXd dof_max)
    : X_HA_(X_HA),
      X_AH_(X_HA.inverse()),
      basis_(std::move(basis)),
      dof_min_(std::move(dof_min)),
      dof_max_(std::move(dof_max)) {
  const Eigen::Index D = dof_min_.size();
  const Eigen::Index b = basis_.vectors.rows();
  if (dof_max_.size() != D)
    throw InvalidArgument("search space: " + std::to_string(D) + " DOF minima but " +
                          std::to_string(dof_max_.size()) + " maxima");
  if (b > 0 && basis_.vectors.cols() != D)
    throw InvalidArgument("search space: the eigengrasps have " +
                          std::to_string(basis_.vectors.cols()) + " components but the hand has " +
                          std::to_string(D) + " DOFs");
  if (basis_.origin.size() != D)
    throw InvalidArgument("search space: the eigengrasp origin has " +
                          std::to_string(basis_.origin.size()) + " entries, expected " +
                          std::to_string(D));
  // A basis assembled by hand may leave the optional parts empty; fill in GraspIt!'s defaults.
  // An empty E must still be b × D so that Eᵀ·a yields D zeros.
  if (b == 0) basis_.vectors.resize(0, D);
  if (basis_.scale.size() == 0) basis_.scale = Eigen::VectorXd::Ones(D);
  if (basis_.amplitude_min.size() == 0) basis_.amplitude_min = Eigen::VectorXd::Constant(b, -4.0);
  if (basis_.amplitude_max.size() == 0) basis_.amplitude_max = Eigen::VectorXd::Constant(b, 4.0);
  if (basis_.scale.size() != D || basis_.amplitude_min.size() != b ||
      basis_.amplitude_max.size() != b)
    throw InvalidArgument(
        "search space: the eigengrasp scale or amplitude limits have the wrong size");
  for (Eigen::Index d = 0; d < D; ++d) {
    if (!(dof_min_[d] <= dof_max_[d]))
      throw InvalidArgument("search space: DOF " + std::to_string(d) + " has limits [" +
                            number(dof_min_[d]) + ", " + number(dof_max_[d]) + "]");
  }

  ranges_ = {{"Tx", -250.0, 250.0, false}, {"Ty", -250.0, 250.0, false},
             {"Tz", -250.0, 350.0, false}, {"theta", 0.0, kPi, false},
             {"phi", -kPi, kPi, true},     {"alpha", 0.0, kPi, false}};
  for (Eigen::Index i = 0; i < b; ++i) {
    ranges_.push_back({"EG " + std::to_string(i), 0.0, 0.0, false});
    setRange(static_cast<int>(ranges_.size()) - 1, basis_.amplitude_min[i],
             basis_.amplitude_max[i]);
  }
}

const VariableRange& SearchSpace::range(int i) const {
  if (i < 0 || i >= size())
    throw InvalidArgument("search variable index " + std::to_string(i) + " is outside [0, " +
                          std::to_string(size()) + ")");
  return ranges_[static_cast<std::size_t>(i)];
}

int SearchSpace::indexOf(const std::string& name) const {
  for (int i = 0; i < size(); ++i)
    if (ranges_[static_cast<std::size_t>(i)].name == name) return i;
  return -1;
}

void SearchSpace::setRange(int i, double min, double max) {
  if (i < 0 || i >= size())
    throw InvalidArgument("search variable index " + std::to_string(i) + " is outside [0, " +
                          std::to_string(size()) + ")");
  VariableRange& r = ranges_[static_cast<std::size_t>(i)];
  if (!std::isfinite(min) || !std::isfinite(max))
    throw InvalidArgument("search variable '" + r.name + "': range [" + number(min) + ", " +
                          number(max) + "] must be finite");
  if (!(min < max))
    throw InvalidArgument("search variable '" + r.name + "': range [" + number(min) + ", " +
                          number(max) + "] is empty (min must be less than max)");
  r.min = min;
  r.max = max;
}

Eigen::Isometry3d SearchSpace::approachPose(const double* state) const {
  Eigen::Isometry3d X_OA = Eigen::Isometry3d::Identity();
  X_OA.linear() = rotationOf(state).toRotationMatrix();
  X_OA.translation() = Eigen::Vector3d(state[kTx], state[kTy], state[kTz]);
  return X_OA;
}

Eigen::Isometry3d SearchSpace::handPose(const double* state) const {
  return approachPose(state) * X_AH_;
}

void SearchSpace::dofValues(const double* state, Eigen::Ref<Eigen::VectorXd> dofs) const {
  const Eigen::Map<const Eigen::VectorXd> amplitudes(state + kFirstAmplitude, amplitudeCount());
  basis_.amplitudesToDofsUnclamped(amplitudes, dofs);
  dofs = dofs.cwiseMax(dof_min_).cwiseMin(dof_max_);
}

void SearchSpace::dofBounds(const double* amplitude_lo, const double* amplitude_hi,
                            Eigen::Ref<Eigen::VectorXd> lo, Eigen::Ref<Eigen::VectorXd> hi) const {
  for (Eigen::Index d = 0; d < dof_min_.size(); ++d) {
    double low = 0.0, high = 0.0, magnitude = std::abs(basis_.origin[d]);
    for (int k = 0; k < amplitudeCount(); ++k) {
      const double e = basis_.scale[d] * basis_.vectors(k, d);
      low += std::min(e * amplitude_lo[k], e * amplitude_hi[k]);
      high += std::max(e * amplitude_lo[k], e * amplitude_hi[k]);
      magnitude += std::abs(e) * std::max(std::abs(amplitude_lo[k]), std::abs(amplitude_hi[k]));
    }
    // dofValues sums in another order (and scales after the sum): its rounding differs from
    // ours by a few ulps of the largest term, far below this pad.
    const double pad = 1e-12 * (1.0 + magnitude);
    lo[d] = std::clamp(basis_.origin[d] + low - pad, dof_min_[d], dof_max_[d]);
    hi[d] = std::clamp(basis_.origin[d] + high + pad, dof_min_[d], dof_max_[d]);
  }
}

void SearchSpace::stateFromPose(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& dofs,
                                double* state_out) const {
  if (dofs.size() != dofCount())
    throw InvalidArgument("search space: " + std::to_string(dofs.size()) +
                          " DOF values given, the hand has " + std::to_string(dofCount()));
  const Eigen::Isometry3d X_OA = X_OH * X_HA_;
  state_out[kTx] = X_OA.translation().x();
  state_out[kTy] = X_OA.translation().y();
  state_out[kTz] = X_OA.translation().z();

  // Taking w ≥ 0 puts the angle in [0, π]; this is GraspIt!'s "flip the axis" step.
  Eigen::Quaterniond q(X_OA.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  state_out[kAlpha] = 2.0 * std::atan2(s, q.w());
  // With no rotation the axis is arbitrary; GraspIt!'s quaternion reports x, giving θ = π/2.
  const Eigen::Vector3d u = s > 0 ? Eigen::Vector3d(q.vec() / s) : Eigen::Vector3d::UnitX();

  if (std::abs(u.x()) > kAxisOnZ || std::abs(u.y()) > kAxisOnZ) {
    state_out[kPhi] = std::atan2(u.y(), u.x());
    state_out[kTheta] = std::atan2(std::hypot(u.x(), u.y()), u.z());
  } else {
    // GraspIt! writes θ = π/2 here, which turns a rotation about ±z into one about x: a wrong
    // pose. The pole is what the axis actually is.
    state_out[kPhi] = 0.0;
    state_out[kTheta] = u.z() >= 0 ? 0.0 : kPi;
  }

  const Eigen::VectorXd amplitudes = basis_.dofsToAmplitudes(dofs);
  for (int i = 0; i < amplitudeCount(); ++i) state_out[kFirstAmplitude + i] = amplitudes[i];
}

std::string SearchSpace::checkState(const double* state, int n) const {
  if (n != size()) {
    std::string names = "Tx, Ty, Tz, theta, phi, alpha";
    if (amplitudeCount() == 1) names += ", EG 0";
    if (amplitudeCount() > 1) names += ", EG 0 … EG " + std::to_string(amplitudeCount() - 1);
    return "wrong number of search variables: expected " + std::to_string(size()) + " (" + names +
           "), got " + std::to_string(n);
  }
  if (n > 0 && state == nullptr) return "no search state given";
  for (int i = 0; i < n; ++i) {
    const VariableRange& r = ranges_[static_cast<std::size_t>(i)];
    const double v = state[i];
    if (std::isnan(v)) return "search variable '" + r.name + "' is NaN";
    if (std::isinf(v)) return "search variable '" + r.name + "' is " + (v > 0 ? "+inf" : "-inf");
    if (v < r.min || v > r.max)
      return "search variable '" + r.name + "' = " + number(v) + " is outside its range [" +
             number(r.min) + ", " + number(r.max) + "]";
  }
  return {};
}

double SearchSpace::stateDistance(const double* a, const double* b, double max_radius) const {
  // The object's reference pose is common to both states and drops out of both terms, so the
  // approach-frame poses in the object frame are enough.
  const double radius =
      std::isfinite(max_radius) && max_radius > 0 ? max_radius : kNonGraspableRadius;
  const Eigen::Vector3d dt(a[kTx] - b[kTx], a[kTy] - b[kTy], a[kTz] - b[kTz]);
  const double d_t = dt.norm() / radius;

  const Eigen::Quaterniond q = rotationOf(a) * rotationOf(b).conjugate();
  const double angle = 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
  const double d_r = 0.5 * angle / kPi;
  return std::max(d_t, d_r);
}

void SearchSpace::toGraspItOrder(const double* state, double* graspit_out) const {
  const int b = amplitudeCount();
  for (int i = 0; i < b; ++i) graspit_out[i] = state[kFirstAmplitude + i];
  for (int i = 0; i < kPositionCount; ++i) graspit_out[b + i] = state[i];
}

void SearchSpace::fromGraspItOrder(const double* graspit, double* state_out) const {
  const int b = amplitudeCount();
  for (int i = 0; i < kPositionCount; ++i) state_out[i] = graspit[b + i];
  for (int i = 0; i < b; ++i) state_out[kFirstAmplitude + i] = graspit[i];
}

}  // namespace evograsp
