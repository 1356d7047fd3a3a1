#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/model/HandModel.h"
#include "core/model/Material.h"
#include "core/model/ObjectModel.h"
#include "core/planners/PlanTypes.h"

namespace evograsp {

struct PhysicsSceneModel;

// DexGraspBench's force-closure test, with its defaults. Units as named.
struct PhysicsParameters {
  double object_mass_kg = 0.1;
  double sliding_friction = 0.6;
  double torsional_friction = 0.02;
  bool graspit_friction = false;  // each link's μ from GraspIt!'s table instead of sliding_friction
  double squeeze_rad = 0.1;       // how much further each closing joint is driven past the grasp
  double squeeze_mm = 5.0;
  double kp_revolute = 5.0;         // position actuator gains: N·m/rad
  double kp_prismatic = 500.0;      // N/m
  double drive_seconds = 0.3;       // pre-grasp to grasp, then grasp to squeeze, each
  double push_acceleration = 10.0;  // m/s²: the disturbing force is this × the object's mass
  double push_seconds = 2.0;
  double max_displacement_mm = 50.0;
  double max_rotation_deg = 15.0;
  double max_penetration_mm = 10.0;
  double timestep = 0.004;         // s
  double contact_patch_mm = 16.0;  // the radius of the patches a link touches with
  // When positive, object patches on concave surface are halved further until their corners
  // stand no more than this in front of their faces (ContactPatches.h): a hull bridging a hollow
  // (a mug's handle) then no longer touches a finger in it. Off by default: at 6 mm the GraspIt!
  // human hand's mug grasps held 46 of 50 instead of 40, but the test ran at half the speed.
  double contact_bulge_mm = 0.0;
  // A push ends early once the object has come to rest under it: when, for this long, it moves
  // too slowly for the time left to carry it a tenth of the way to a limit. 0 runs every push in
  // full.
  double settle_seconds = 0.2;
  int max_contacts = 300;  // MuJoCo's contact buffer; a full buffer is reported
  // Unit directions of the pushes, in the object frame; default ±x, ±y, ±z.
  std::vector<Eigen::Vector3d> directions = {Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX(),
                                             Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitY(),
                                             Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
};

struct PushResult {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  double displacement_mm = 0.0;
  double rotation_deg = 0.0;
  bool held = false;
  double seconds = 0.0;  // simulated: less than the push time when it settled or passed a limit
};

struct PhysicsResult {
  bool held = false;
  std::string failure;  // why not held, in words; empty when held
  std::vector<PushResult> directions;
  double penetration_mm = 0.0;        // deepest hand–object penetration at the start
  std::vector<std::string> warnings;  // MuJoCo's (instability, buffer overflow) and the scene's
  double seconds = 0.0;               // wall time
};

// One moment of a test, for playing it back: the hand where it is relative to the object.
struct PhysicsFrame {
  enum class Phase { Close, Squeeze, Settle, Push };
  Phase phase = Phase::Close;
  int direction = -1;  // the push, an index into PhysicsParameters::directions; -1 before them
  double seconds = 0;  // simulated, from the start of the phase (of the push)
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd joint_values;  // the hand's joints (mm, rad)
};

// What a caller may add to a test: a stop, and a recording of it.
struct PhysicsHooks {
  const StopToken* stop = nullptr;  // a test that is stopped is not held: failure "stopped"
  std::function<void(const PhysicsFrame&)> record;  // every frame_seconds of simulated time
  double frame_seconds = 0.02;
};

// A hand and an object compiled once into a MuJoCo model: the palm a mocap body placed at each
// grasp's pose, each DOF a position actuator on its driving joint, couplings equality
// constraints, the object a free body with the given mass and inertia from its mesh. Both touch
// through contact patches (ContactPatches.h), as MuJoCo 2.2 finds one contact per pair of
// meshes and collides each as its convex hull. Immutable: simulate() may run on many threads.
class PhysicsScene {
 public:
  // Throws InvalidArgument for impossible parameters, and Error for an object mesh that is not
  // closed or has no volume, or a hand with no DOF that closes.
  PhysicsScene(const HandModel& hand, const ObjectModel& object, PhysicsParameters parameters,
               const FrictionTable& friction = {});
  ~PhysicsScene();
  PhysicsScene(const PhysicsScene&) = delete;
  PhysicsScene& operator=(const PhysicsScene&) = delete;

  // The test of one grasp: the hand at X_OH (hand in object frame) starting at `start_dofs`,
  // driven to `grasp_dofs`, then squeezed, then each push from that state.
  // `start_joints`, when given, is the start's joint values (a closed grasp's, where breakaway
  // joints stopped apart from their DOF); the couplings then pull them back as the hand closes.
  PhysicsResult simulate(const Eigen::Isometry3d& X_OH, const Eigen::VectorXd& start_dofs,
                         const Eigen::VectorXd& grasp_dofs,
                         const Eigen::VectorXd* start_joints = nullptr,
                         const PhysicsHooks& hooks = {}) const;

  const PhysicsParameters& parameters() const;
  // What applies to every grasp in this scene (e.g. a non-convex object's hull).
  const std::vector<std::string>& warnings() const;

 private:
  std::unique_ptr<PhysicsSceneModel> model_;
};

}  // namespace evograsp
