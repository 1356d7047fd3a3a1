#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/Commands.h"
#include "app/cli/PhysicsArgs.h"
#include "app/cli/PlanArgs.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/physics/PhysicsBatch.h"
#include "core/planners/PlanJson.h"
#include "core/planners/Planning.h"

namespace evograsp::cli {

namespace {

// Progress on stderr about once a second, so a long run shows it is alive.
class ProgressPrinter final : public PlanObserver {
 public:
  void onSnapshot(const PlanSnapshot& s) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    std::cerr << "  generation " << s.generation << ", " << s.evaluations << " evaluations, best "
              << s.best_energy << ", " << s.illegal_repeats << " illegal repeats, " << s.elapsed_s
              << " s\n";
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

namespace {

// --simulate: each final grasp's physics check, started at its closed posture, as "physics".
void simulateFinalGrasps(const GraspProblem& problem, const PlanResult& result,
                         const PhysicsParameters& parameters, int threads, nlohmann::json& out) {
  const PhysicsScene scene(problem.hand(), problem.object(), parameters);
  for (const std::string& w : scene.warnings()) std::cerr << "warning: " << w << "\n";
  ThreadPool pool(threads);
  const std::vector<PhysicsResult> results = simulateGrasps(scene, physicsGrasps(result), pool);
  int held = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    held += results[i].held;
    out["final_grasps"][i]["physics"] = physicsResultJson(results[i]);
  }
  out["physics_parameters"] = physicsParametersJson(parameters);
  std::cerr << "physics: " << held << " of " << result.final_grasps.size()
            << " final grasps held\n";
}

}  // namespace

nlohmann::json runPlan(const CommandLine& args) {
  std::set<std::string> accepted = planOptionNames();
  accepted.insert({"hand", "object", "scale", "out", "contacts"});
  for (const std::string& name : physicsOptionNames()) accepted.insert(name);
  args.accept(withHandFileOptions(accepted), {"no-cache", "simulate"});
  const std::optional<PhysicsParameters> physics = simulateArg(args);
  const PlanRequest request = planRequestFromArgs(args);
  const auto problem = loadProblem(args);
  SearchSpace space = problem->space();
  if (const auto ranges = args.get("range")) applyRanges(*ranges, space);
  const PlanRequest r = resolved(request, space);

  ProgressPrinter progress;
  std::cerr << "planning with " << r.planner << " (seed " << r.seed << ")\n";
  const PlanResult result = plan(*problem, space, r, &progress);
  nlohmann::json out = planResultJson(result, r, *problem, space);
  if (physics) simulateFinalGrasps(*problem, result, *physics, r.threads, out);
  int closures = 0;
  for (const RankedFinalGrasp& g : result.final_grasps) closures += g.grasp.quality.force_closure;
  std::cerr << "done: " << result.evaluations << " evaluations in " << result.seconds << " s, best "
            << (result.best.empty() ? 0.0 : result.best[0].energy) << ", " << closures << " of "
            << result.final_grasps.size() << " final grasps in force closure\n";
  if (const auto file = args.get("out")) {
    std::ofstream f(*file);
    if (!f) throw Error(*file + ": cannot write the plan result");
    f << out.dump(2) << "\n";
  }
  return out;
}

}  // namespace evograsp::cli
