#include "core/physics/PhysicsBatch.h"

#include <mutex>

namespace evograsp {

std::vector<PhysicsGrasp> physicsGrasps(const PlanResult& result) {
  std::vector<PhysicsGrasp> grasps;
  for (const RankedFinalGrasp& g : result.final_grasps) {
    const ExecutedGrasp& e = g.grasp.grasp;
    grasps.push_back({e.X_OH, e.dofs, e.dofs, e.joint_values});
  }
  return grasps;
}

std::vector<PhysicsResult> simulateGrasps(
    const PhysicsScene& scene, const std::vector<PhysicsGrasp>& grasps, ThreadPool& pool,
    const StopToken* stop, const std::function<void(std::size_t, const PhysicsResult&)>& done) {
  std::vector<PhysicsResult> results(grasps.size());
  std::mutex report;
  PhysicsHooks hooks;
  hooks.stop = stop;
  pool.parallelFor(
      grasps.size(),
      [&](std::size_t begin, std::size_t end, int) {
        for (std::size_t i = begin; i < end; ++i) {
          const PhysicsGrasp& g = grasps[i];
          if (stop && stop->stopRequested()) {
            results[i].failure = "not run";
          } else {
            results[i] = scene.simulate(g.X_OH, g.start_dofs, g.grasp_dofs,
                                        g.start_joints ? &*g.start_joints : nullptr, hooks);
          }
          if (done) {
            const std::lock_guard<std::mutex> lock(report);
            done(i, results[i]);
          }
        }
      },
      1);
  return results;
}

}  // namespace evograsp
