#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/SharedProblems.h"
#include "app/cli/TimeCurveRecorder.h"
#include "core/physics/PhysicsCheck.h"
#include "core/planners/PlanRequest.h"

namespace evograsp::cli {

// One cell of the comparison matrix: pair × planner × seed.
struct RunSpec {
  std::size_t index = 0;  // in matrix order
  std::size_t pair = 0;
  std::string planner;
  std::uint64_t seed = 0;
  int threads = 1;
};

// What a run left: its measures, or the error that ended it (a pair that did not load, a plan
// that threw, or a stop request that cut it short).
struct RunRow {
  RunSpec spec;
  bool measured = false;              // the plan returned (it may still have been cut short)
  std::optional<double> best_energy;  // none when no legal state was found
  long evaluations = 0;
  long illegal_repeats = 0;    // colliding states evaluated besides, the rest of the cost
  double seconds = 0.0;        // search and final stage
  double final_seconds = 0.0;  // of which the final stage
  int final_grasps = 0;
  int force_closure_final = 0;  // final grasps in force closure
  // With --simulate: final grasps the physics check held, and of them those in force closure.
  std::optional<int> physics_held;
  int physics_force_closure_held = 0;
  std::string physics_error;  // why the physics check could not run; the plan's row stands
  std::string stop_reason;
  std::string contact_mode;  // of the pair's problem; empty when it failed to load
  std::string error;         // empty for a run that finished
  PerformanceCurves curves;
  std::vector<TimePoint> time_curve;

  bool ok() const { return error.empty(); }
};

// Plans once with `base` made into the spec's planner, seed and threads, then, given `physics`,
// tests each final grasp in it. Never throws: every failure becomes the row's error.
RunRow runComparisonRun(const RunSpec& spec, const SharedProblems::Loaded& pair,
                        const PlanRequest& base, const StopToken& stop,
                        const PhysicsParameters* physics = nullptr);

// The row as written to runs.jsonl and summary.json (without the curves).
nlohmann::json runRowJson(const RunRow& row, const ModelPair& pair);

}  // namespace evograsp::cli
