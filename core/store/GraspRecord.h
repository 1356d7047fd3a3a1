#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace evograsp::store {

// What a grasp database holds, as values: one planning job's run and its final grasps.

struct ContactRecord {
  int link = -1;
  Eigen::Vector3d point_O = Eigen::Vector3d::Zero();    // mm, object frame
  Eigen::Vector3d normal_O = Eigen::Vector3d::UnitZ();  // into the object
  double mu = 0.0;
};

struct GraspRecord {
  int rank = 0;
  std::vector<double> state;  // the pre-grasp it closed from (thesis chromosome)
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs, joints;
  double q_pre = 0, q_final = 0, epsilon = 0, volume = 0;
  bool force_closure = false;
  std::optional<bool> physics_held;  // when it was simulated
  std::string physics;               // the physics result as JSON; empty when not simulated
  std::vector<ContactRecord> contacts;
};

// A hand or an object, identified by the content hash of what its files hold.
struct ModelRecord {
  std::string hash;  // empty for a model that failed to load
  std::string name;
  std::string path;
};

struct RunRecord {
  std::string job;  // the job's key: same hand, object, planner, parameters and seed
  ModelRecord hand, object;
  std::string planner;
  std::string parameters;  // JSON
  std::uint64_t seed = 0;
  std::string version;  // EvoGrasp's
  double seconds = 0;
  std::string status = "done";  // or "failed"
  std::string error;
  std::vector<GraspRecord> grasps;
};

// One stored grasp with the run it came from.
struct StoredGrasp {
  std::string job, planner;
  std::uint64_t seed = 0;
  ModelRecord hand, object;
  GraspRecord grasp;
};

}  // namespace evograsp::store
