#include "core/physics/PhysicsCheck.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/Errors.h"
#include "core/kinematics/HandState.h"
#include "core/physics/PhysicsSceneModel.h"
#include "core/physics/StartPenetration.h"

namespace evograsp {

namespace {

// How often a push looks whether the object has passed a limit.
constexpr int kPushCheckSteps = 10;

const char* const kWarningNames[mjNWARNING] = {
    "near-singular inertia",
    "contact buffer full",
    "constraint buffer full",
    "visual geom buffer full",
    "bad number in qpos",
    "bad number in qvel",
    "bad number in qacc (unstable; MuJoCo reset the simulation)",
    "bad number in ctrl"};

// Each MuJoCo joint's value for a posture, from the DOFs (MuJoCo's units).
void setPosture(const PhysicsSceneModel& s, const Eigen::VectorXd& dofs, mjData& d) {
  std::vector<double> q(s.joints.size());
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const SimJoint& joint = s.joints[j];
    q[j] = joint.driver < 0 ? joint.dof_scale * dofs[joint.dof]
                            : joint.multiplier * q[static_cast<std::size_t>(joint.driver)];
    d.qpos[joint.qpos] = q[j] * joint.unit;
  }
}

// The actuators' targets for a posture.
void setTargets(const PhysicsSceneModel& s, const Eigen::VectorXd& dofs, mjData& d) {
  for (const SimJoint& joint : s.joints)
    if (joint.driver < 0)
      d.ctrl[s.actuator_of_dof[static_cast<std::size_t>(joint.dof)]] =
          joint.dof_scale * dofs[joint.dof] * joint.unit;
}

Eigen::Vector3d objectPosition(const PhysicsSceneModel& s, const mjData& d) {
  const mjtNum* p = d.xpos + 3 * s.object_body;
  return Eigen::Vector3d(p[0], p[1], p[2]) * 1000.0;
}

Eigen::Quaterniond objectRotation(const PhysicsSceneModel& s, const mjData& d) {
  const mjtNum* q = d.xquat + 4 * s.object_body;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

// Steps one test, telling its hooks: each step may record a frame, and a stop ends the test.
class Stepper {
 public:
  Stepper(const PhysicsSceneModel& s, const PhysicsHooks& hooks) : s_(s), hooks_(hooks) {}

  void beginPhase(PhysicsFrame::Phase phase, int direction = -1) {
    phase_ = phase;
    direction_ = direction;
    steps_ = 0;
  }
  // False once the test is stopped: the caller ends the test.
  bool step(mjData& d) {
    if (hooks_.stop && hooks_.stop->stopRequested()) return false;
    if (hooks_.record && steps_ % framePeriod() == 0) hooks_.record(frame(d));
    mj_step(s_.mj.get(), &d);
    ++steps_;
    return true;
  }
  bool stopped() const { return hooks_.stop && hooks_.stop->stopRequested(); }

 private:
  long framePeriod() const {
    return std::max(1L, std::lround(hooks_.frame_seconds / s_.mj->opt.timestep));
  }
  PhysicsFrame frame(const mjData& d) const {
    PhysicsFrame f;
    f.phase = phase_;
    f.direction = direction_;
    f.seconds = static_cast<double>(steps_) * s_.mj->opt.timestep;
    Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity(), X_WH = Eigen::Isometry3d::Identity();
    X_WO.linear() = objectRotation(s_, d).toRotationMatrix();
    X_WO.translation() = objectPosition(s_, d);
    const mjtNum* q = d.mocap_quat + 4 * s_.palm_mocap;
    X_WH.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    const mjtNum* t = d.mocap_pos + 3 * s_.palm_mocap;
    X_WH.translation() = 1000.0 * Eigen::Vector3d(t[0], t[1], t[2]);
    f.X_OH = X_WO.inverse() * X_WH;
    f.joint_values.resize(static_cast<Eigen::Index>(s_.joints.size()));
    for (std::size_t j = 0; j < s_.joints.size(); ++j)
      f.joint_values[static_cast<Eigen::Index>(j)] =
          d.qpos[s_.joints[j].qpos] / (s_.joints[j].axis_sign * s_.joints[j].unit);
    return f;
  }

  const PhysicsSceneModel& s_;
  const PhysicsHooks& hooks_;
  PhysicsFrame::Phase phase_ = PhysicsFrame::Phase::Close;
  int direction_ = -1;
  long steps_ = 0;
};

bool run(const mjModel& m, mjData& d, double seconds, Stepper& stepper) {
  const auto steps = static_cast<long>(std::ceil(seconds / m.opt.timestep));
  for (long i = 0; i < steps; ++i)
    if (!stepper.step(d)) return false;
  return true;
}

// Targets moved linearly from `from` to `to` over `seconds`.
bool drive(const PhysicsSceneModel& s, mjData& d, const Eigen::VectorXd& from,
           const Eigen::VectorXd& to, double seconds, Stepper& stepper) {
  const mjModel& m = *s.mj;
  const auto steps = std::max(1L, static_cast<long>(std::ceil(seconds / m.opt.timestep)));
  for (long i = 1; i <= steps; ++i) {
    setTargets(s, from + (to - from) * (static_cast<double>(i) / static_cast<double>(steps)), d);
    if (!stepper.step(d)) return false;
  }
  return true;
}

// The object's linear (mm/s) and angular (°/s) speed.
std::pair<double, double> objectSpeed(const PhysicsSceneModel& s, const mjModel& m,
                                      const mjData& d) {
  const mjtNum* v = d.qvel + m.jnt_dofadr[m.body_jntadr[s.object_body]];
  return {1000.0 * mju_norm3(v), 180.0 / M_PI * mju_norm3(v + 3)};
}

PushResult push(const PhysicsSceneModel& s, const MujocoState& squeezed, mjData& d,
                const Eigen::Vector3d& direction, Stepper& stepper) {
  const PhysicsParameters& p = s.parameters;
  const mjModel& m = *s.mj;
  squeezed.restore(m, d);
  mj_kinematics(&m, &d);
  PushResult r;
  r.force_n = direction.normalized() * p.push_acceleration * p.object_mass_kg;
  for (int k = 0; k < 3; ++k) d.xfrc_applied[6 * s.object_body + k] = r.force_n[k];
  const Eigen::Vector3d p0 = objectPosition(s, d);
  const Eigen::Quaterniond q0 = objectRotation(s, d);
  const auto steps = static_cast<long>(std::ceil(p.push_seconds / m.opt.timestep));
  double at_rest_since = -1.0;
  for (long i = 1; i <= steps; ++i) {
    if (!stepper.step(d)) {
      r.held = false;
      break;
    }
    if (i % kPushCheckSteps != 0 && i != steps) continue;
    r.seconds = static_cast<double>(i) * m.opt.timestep;
    r.displacement_mm = (objectPosition(s, d) - p0).norm();
    r.rotation_deg = q0.angularDistance(objectRotation(s, d)) * 180.0 / M_PI;
    r.held = r.displacement_mm < p.max_displacement_mm && r.rotation_deg < p.max_rotation_deg;
    // Past a limit the object is lost: nothing in the test pushes it back.
    if (!r.held) break;
    const auto [speed, spin] = objectSpeed(s, m, d);
    const double left = p.push_seconds - r.seconds;
    const bool at_rest = speed * left < 0.1 * (p.max_displacement_mm - r.displacement_mm) &&
                         spin * left < 0.1 * (p.max_rotation_deg - r.rotation_deg);
    if (!at_rest || p.settle_seconds <= 0) {
      at_rest_since = -1.0;
    } else if (at_rest_since < 0) {
      at_rest_since = r.seconds;
    } else if (r.seconds - at_rest_since >= p.settle_seconds) {
      break;
    }
  }
  return r;
}

// The warnings raised between `since` (null: the start) and `now`.
void collectWarnings(const mjWarningStat* now, const mjWarningStat* since,
                     std::vector<std::string>& warnings, bool& unstable) {
  for (int w = 0; w < mjNWARNING; ++w)
    if (const int count = now[w].number - (since ? since[w].number : 0); count > 0) {
      warnings.push_back(std::string("MuJoCo: ") + kWarningNames[w] + " (" + std::to_string(count) +
                         " times)");
      unstable = unstable || w == mjWARN_BADQACC || w == mjWARN_BADQPOS || w == mjWARN_BADQVEL;
    }
}

}  // namespace

PhysicsScene::PhysicsScene(const HandModel& hand, const ObjectModel& object,
                           PhysicsParameters parameters, const FrictionTable& friction)
    : model_(std::make_unique<PhysicsSceneModel>()) {
  model_->parameters = std::move(parameters);
  model_->hand = hand;
  model_->object = object;
  buildPhysicsModel(*model_, hand, object, friction);
}

PhysicsScene::~PhysicsScene() = default;

const PhysicsParameters& PhysicsScene::parameters() const {
  return model_->parameters;
}
const std::vector<std::string>& PhysicsScene::warnings() const {
  return model_->warnings;
}

PhysicsResult PhysicsScene::simulate(const Eigen::Isometry3d& X_OH,
                                     const Eigen::VectorXd& start_dofs,
                                     const Eigen::VectorXd& grasp_dofs,
                                     const Eigen::VectorXd* start_joints,
                                     const PhysicsHooks& hooks) const {
  const auto start_time = std::chrono::steady_clock::now();
  const PhysicsSceneModel& s = *model_;
  const PhysicsParameters& p = s.parameters;
  if (start_dofs.size() != s.dof_count || grasp_dofs.size() != s.dof_count)
    throw InvalidArgument("physics: the hand has " + std::to_string(s.dof_count) +
                          " DOFs, the grasp gives " + std::to_string(grasp_dofs.size()));
  if (start_joints && start_joints->size() != static_cast<Eigen::Index>(s.joints.size()))
    throw InvalidArgument("physics: the hand has " + std::to_string(s.joints.size()) +
                          " joints, the start gives " + std::to_string(start_joints->size()));
  if (!start_dofs.allFinite() || !grasp_dofs.allFinite() || !X_OH.matrix().allFinite() ||
      (start_joints && !start_joints->allFinite()))
    throw InvalidArgument("physics: the grasp's pose and DOFs must be finite");
  PhysicsResult result;
  result.warnings = s.warnings;
  io::MujocoWarningScope scope(result.warnings);
  const mjModel& m = *s.mj;
  const MujocoDataPool::Lease d = s.data.acquire(m);
  MujocoState squeezed;
  const Eigen::Quaterniond q(X_OH.linear());
  for (int k = 0; k < 3; ++k) d->mocap_pos[3 * s.palm_mocap + k] = X_OH.translation()[k] / 1000.0;
  const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
  for (int k = 0; k < 4; ++k) d->mocap_quat[4 * s.palm_mocap + k] = wxyz[k];
  setPosture(s, start_dofs, *d);
  if (start_joints)
    for (std::size_t j = 0; j < s.joints.size(); ++j)
      d->qpos[s.joints[j].qpos] =
          s.joints[j].axis_sign * (*start_joints)[static_cast<Eigen::Index>(j)] * s.joints[j].unit;
  setTargets(s, start_dofs, *d);
  mj_forward(&m, d.get());
  Eigen::VectorXd joints(s.hand.jointCount());
  if (start_joints)
    joints = *start_joints;
  else
    computeJointValues(s.hand, start_dofs, joints);
  result.penetration_mm = startPenetrationMm(s.hand, s.object, *s.object_bins, X_OH, joints);
  bool unstable = false;
  if (result.penetration_mm > p.max_penetration_mm) {
    result.failure = "the hand starts inside the object";
  } else {
    const Eigen::VectorXd squeeze =
        grasp_dofs + Eigen::Map<const Eigen::VectorXd>(s.squeeze.data(), s.dof_count);
    Stepper stepper(s, hooks);
    stepper.beginPhase(PhysicsFrame::Phase::Close);
    bool going = drive(s, *d, start_dofs, grasp_dofs, p.drive_seconds, stepper);
    stepper.beginPhase(PhysicsFrame::Phase::Squeeze);
    going = going && drive(s, *d, grasp_dofs, squeeze, p.drive_seconds, stepper);
    stepper.beginPhase(PhysicsFrame::Phase::Settle);
    going = going && run(m, *d, p.drive_seconds, stepper);
    squeezed.save(m, *d);
    result.held = going;
    for (std::size_t i = 0; going && i < p.directions.size(); ++i) {
      stepper.beginPhase(PhysicsFrame::Phase::Push, static_cast<int>(i));
      result.directions.push_back(push(s, squeezed, *d, p.directions[i], stepper));
      result.held = result.held && result.directions.back().held;
      collectWarnings(d->warning, squeezed.warnings(), result.warnings, unstable);
      going = !stepper.stopped();
    }
    if (stepper.stopped()) {
      result.held = false;
      result.failure = "stopped";
    } else if (!result.held) {
      result.failure = "the object slipped";
    }
  }
  collectWarnings(result.directions.empty() ? d->warning : squeezed.warnings(), nullptr,
                  result.warnings, unstable);
  if (unstable && result.failure != "stopped") {
    result.held = false;
    result.failure = "the simulation went unstable";
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  return result;
}

}  // namespace evograsp
