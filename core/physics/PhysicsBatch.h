#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/parallel/ThreadPool.h"
#include "core/physics/PhysicsCheck.h"

namespace evograsp {

// One grasp to test: the hand at X_OH, driven from start_dofs to grasp_dofs; start_joints when
// the start is a closed grasp's posture (PhysicsScene::simulate).
struct PhysicsGrasp {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd start_dofs, grasp_dofs;
  std::optional<Eigen::VectorXd> start_joints;
};

// A plan's final grasps, each started at its closed posture.
std::vector<PhysicsGrasp> physicsGrasps(const PlanResult& result);

// Tests every grasp on the pool's threads, one grasp per task; results in the grasps' order,
// the same whatever the thread count. `done`, when given, hears each result as it comes, from
// the thread that computed it, one call at a time. A stop ends the running tests ("stopped")
// and starts no more: those are "not run".
std::vector<PhysicsResult> simulateGrasps(
    const PhysicsScene& scene, const std::vector<PhysicsGrasp>& grasps, ThreadPool& pool,
    const StopToken* stop = nullptr,
    const std::function<void(std::size_t, const PhysicsResult&)>& done = {});

}  // namespace evograsp
