#pragma once

// What PhysicsScene keeps of its compiled MuJoCo model; shared by the scene's build and its
// simulation, and nothing else.
#include "core/geometry/TriangleBins.h"
#include "core/io/MujocoCompile.h"
#include "core/physics/MujocoDataPool.h"
#include "core/physics/PhysicsCheck.h"

namespace evograsp {

// One hand joint in MuJoCo: its qpos address and how its value follows the DOFs.
struct SimJoint {
  int qpos = 0;
  double unit = 1.0;  // internal (mm, rad) to MuJoCo's (m, rad)
  int driver = -1;    // index of the SimJoint it follows; -1 when it drives DOF `dof`
  double multiplier = 1.0;
  int dof = -1;
  double dof_scale = 1.0;
  double axis_sign = 1.0;  // q = axis_sign × the hand joint's value
};

struct PhysicsSceneModel {
  PhysicsParameters parameters;
  HandModel hand;
  ObjectModel object;
  io::MujocoModel mj{nullptr, mj_deleteModel};
  std::vector<SimJoint> joints;
  std::vector<int> actuator_of_dof;  // actuator index per DOF
  std::vector<double> squeeze;       // per DOF: how far past the grasp it is driven
  int dof_count = 0;
  int object_body = -1, object_qpos = -1, palm_mocap = -1;
  std::vector<std::string> warnings;
  std::unique_ptr<TriangleBins> object_bins;  // for the start-penetration check
  mutable MujocoDataPool data;                // one mjData per test running
};

// Builds the scene's MuJoCo model from the hand and the object (PhysicsSceneBuild.cpp).
void buildPhysicsModel(PhysicsSceneModel& model, const HandModel& hand, const ObjectModel& object,
                       const FrictionTable& friction);

}  // namespace evograsp
