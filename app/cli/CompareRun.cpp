#include "app/cli/CompareRun.h"

#include <cmath>

#include "core/energy/ContactMode.h"
#include "core/physics/PhysicsBatch.h"
#include "core/planners/Planning.h"

namespace evograsp::cli {

namespace {

void fillFromResult(const PlanResult& result, RunRow& row) {
  row.measured = true;
  if (!result.best.empty() && std::isfinite(result.best.front().energy))
    row.best_energy = result.best.front().energy;
  row.evaluations = result.evaluations;
  row.illegal_repeats = result.illegal_repeats;
  row.seconds = result.seconds;
  row.final_seconds = result.final_seconds;
  row.final_grasps = static_cast<int>(result.final_grasps.size());
  for (const RankedFinalGrasp& g : result.final_grasps)
    row.force_closure_final += g.grasp.quality.force_closure ? 1 : 0;
  row.stop_reason = toString(result.stop_reason);
  row.curves = result.curves;
}

// Each final grasp in the physics check, started at its closed posture.
void simulateFinalGrasps(const PlanResult& result, const GraspProblem& problem,
                         const PhysicsParameters& physics, int threads, RunRow& row) {
  try {
    const PhysicsScene scene(problem.hand(), problem.object(), physics);
    ThreadPool pool(threads);
    const std::vector<PhysicsResult> results = simulateGrasps(scene, physicsGrasps(result), pool);
    int held = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
      held += results[i].held;
      row.physics_force_closure_held +=
          results[i].held && result.final_grasps[i].grasp.quality.force_closure;
    }
    row.physics_held = held;
  } catch (const std::exception& e) {
    row.physics_error = e.what();
  }
}

}  // namespace

RunRow runComparisonRun(const RunSpec& spec, const SharedProblems::Loaded& pair,
                        const PlanRequest& base, const StopToken& stop,
                        const PhysicsParameters* physics) {
  RunRow row;
  row.spec = spec;
  if (!pair.problem) {
    row.error = pair.error;
    return row;
  }
  row.contact_mode = contactModeName(pair.problem->contactMode());
  PlanRequest request = base;
  request.planner = spec.planner;
  request.seed = spec.seed;
  request.threads = spec.threads;
  try {
    TimeCurveRecorder times;
    const PlanResult result = plan(*pair.problem, *pair.space, request, &times, &stop);
    fillFromResult(result, row);
    if (physics && result.stop_reason != StopReason::StopRequested)
      simulateFinalGrasps(result, *pair.problem, *physics, request.threads, row);
    row.time_curve = times.take();
    // The seconds curve ends where the search did, holding its final best.
    if (row.best_energy)
      row.time_curve.push_back({result.seconds - result.final_seconds, *row.best_energy});
    // A run cut short is no sample of the planner's budget, so it stays out of the statistics.
    if (result.stop_reason == StopReason::StopRequested)
      row.error = "interrupted before the end of its budget";
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  return row;
}

nlohmann::json runRowJson(const RunRow& row, const ModelPair& pair) {
  const auto orNull = [&](auto value) {
    return row.measured ? nlohmann::json(value) : nlohmann::json(nullptr);
  };
  return {{"pair", pair.label()},
          {"hand", pair.hand},
          {"object", pair.object},
          {"planner", row.spec.planner},
          {"seed", row.spec.seed},
          {"threads", row.spec.threads},
          {"contact_mode",
           row.contact_mode.empty() ? nlohmann::json(nullptr) : nlohmann::json(row.contact_mode)},
          {"best_energy", row.best_energy ? nlohmann::json(*row.best_energy) : nullptr},
          {"evaluations", orNull(row.evaluations)},
          {"illegal_repeats", orNull(row.illegal_repeats)},
          {"seconds", orNull(row.seconds)},
          {"final_seconds", orNull(row.final_seconds)},
          {"final_grasps", orNull(row.final_grasps)},
          {"force_closure_final", orNull(row.force_closure_final)},
          {"physics_held", row.physics_held ? nlohmann::json(*row.physics_held) : nullptr},
          {"physics_force_closure_held",
           row.physics_held ? nlohmann::json(row.physics_force_closure_held) : nullptr},
          {"physics_error",
           row.physics_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(row.physics_error)},
          {"stop_reason",
           row.stop_reason.empty() ? nlohmann::json(nullptr) : nlohmann::json(row.stop_reason)},
          {"error", row.ok() ? nlohmann::json(nullptr) : nlohmann::json(row.error)}};
}

}  // namespace evograsp::cli
