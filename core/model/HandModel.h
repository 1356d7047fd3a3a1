#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "core/geometry/TriangleMesh.h"
#include "core/model/EigenGraspBasis.h"
#include "core/model/Material.h"

namespace evograsp {

using Vector6d = Eigen::Matrix<double, 6, 1>;

enum class JointType { Revolute, Prismatic };

// One DH joint (GraspIt!'s standard convention A = Rz(θ)·Tz(d)·Tx(a)·Rx(α)). Its value is
// ratio × (DOF value); the DH variable is value + offset (θ for revolute, d for prismatic).
struct Joint {
  JointType type = JointType::Revolute;
  int chain = 0;
  int dof = 0;
  double ratio = 1.0;
  double offset = 0.0;  // rad (revolute) or mm (prismatic)
  double theta = 0.0;   // constant part; unused for revolute joints
  double d = 0.0;       // constant part; unused for prismatic joints
  double a = 0.0;       // mm
  double alpha = 0.0;   // rad
  double min = 0.0;     // limits on the joint value, rad or mm
  double max = 0.0;
  // A fixed transform ahead of the DH motion, A = X_pre·Rz(θ)·Tz(d)·Tx(a)·Rx(α): identity for
  // GraspIt! hands; a URDF joint's origin turned so that its axis is z.
  Eigen::Isometry3d X_pre = Eigen::Isometry3d::Identity();
};

enum class DofType { Rigid, Breakaway, Compliant };

// A degree of freedom: what the planner and autoGrasp move. Drives one or more joints.
struct Dof {
  DofType type = DofType::Rigid;
  double default_velocity = 0.0;  // sign and speed of closing; 0 = never moved by autoGrasp
  double max_effort = 0.0;
  double default_value = 0.0;
  double breakaway_torque = 0.0;
  double min = 0.0;  // intersection of the coupled joints' limits, in DOF units
  double max = 0.0;
  std::vector<int> joints;  // global joint indices, in chain order
};

// A rigid body of the hand. Link 0 is the palm (the hand frame); finger links hang on the frame
// after their last joint.
struct Link {
  std::string name;  // "palm" or "chain<c>_link<k>"
  std::string body;  // the body file's stem, e.g. "link2"
  std::string source_file;
  int chain = -1;       // -1 for the palm
  int index = 0;        // index within its chain
  int last_joint = -1;  // global joint index the link is attached after; -1 for the palm
  bool collides = true;
  TriangleMesh mesh;  // in the link frame, mm
  Material material;
  double mass_g = 300.0;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();
};

struct Chain {
  Eigen::Isometry3d X_HB = Eigen::Isometry3d::Identity();  // chain base in the hand frame
  int first_joint = 0;
  int joint_count = 0;
  std::vector<int> links;  // global link indices
};

// A preset contact point on a link where the hand is expected to touch the object.
struct VirtualContact {
  int link = 0;
  Eigen::Vector3d p_L = Eigen::Vector3d::Zero();             // location, link frame
  Eigen::Vector3d n_L = Eigen::Vector3d::UnitZ();            // unit outward normal, link frame
  Eigen::Quaterniond R_LC = Eigen::Quaterniond::Identity();  // contact frame, z = normal
  double mu = 0.0;
  std::vector<Vector6d> friction_edges;
};

// Immutable description of a hand, built by a loader. Per-evaluation state lives in HandState.
struct HandModel {
  std::string name;
  std::string type;
  std::string source_file;
  std::string source_format = "graspit";  // the loader that read source_file
  // Where the eigengrasps came from: the eigengrasp file's path, or "identity" (one per DOF).
  std::string eigengrasp_source = "identity";
  std::vector<Link> links;  // links[0] is the palm
  std::vector<Chain> chains;
  std::vector<Joint> joints;
  std::vector<Dof> dofs;
  std::vector<VirtualContact> virtual_contacts;
  Eigen::Isometry3d X_HA = Eigen::Isometry3d::Identity();  // approach frame in the hand frame
  EigenGraspBasis eigengrasps;
  std::vector<std::pair<int, int>> disabled_collisions;  // link pairs declared in the file
  std::vector<std::string> warnings;  // what the loader accepted but corrected (e.g. clamping)

  int dofCount() const { return static_cast<int>(dofs.size()); }
  int jointCount() const { return static_cast<int>(joints.size()); }
  int linkCount() const { return static_cast<int>(links.size()); }

  Eigen::VectorXd dofMin() const;
  Eigen::VectorXd dofMax() const;
  // Clamps each DOF into its range, in place.
  void clampDofs(Eigen::Ref<Eigen::VectorXd> dof_values) const;
  // Approach direction (the approach frame's z axis) in the hand frame.
  Eigen::Vector3d approachDirection() const { return X_HA.linear().col(2); }
  // Index of the link (chain, index-in-chain); chain < 0 means the palm. -1 when absent.
  int findLink(int chain, int index) const;
};

// Sets each DOF's range to what all its joints' limits allow (limits divided by the ratio); the
// loaders check the result (finite, not empty) and name the file.
void intersectJointLimits(HandModel& hand);

// The approach frame as GraspIt! builds it from <approachDirection>: origin at the reference
// point, z along the direction, x from the world x (or y when nearly parallel), orthonormal.
Eigen::Isometry3d approachFrame(const Eigen::Vector3d& reference, const Eigen::Vector3d& direction);

}  // namespace evograsp
