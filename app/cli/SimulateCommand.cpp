#include <fstream>
#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/PhysicsArgs.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/io/ResourceLocator.h"
#include "core/physics/PhysicsBatch.h"
#include "core/planners/PlanJson.h"

namespace evograsp::cli {

namespace {

nlohmann::json readPlanFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open the plan result");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(file + ": not valid JSON: " + e.what());
  }
}

PhysicsGrasp graspFromJson(const nlohmann::json& g, const HandModel& hand,
                           const std::string& where) {
  PhysicsGrasp grasp;
  try {
    grasp.X_OH = poseFromJson(g.at("pose"));
    grasp.grasp_dofs = checkedDofs(numbersFromJson(g.at("dofs"), "dofs"), hand, where + ".dofs");
    grasp.start_dofs = grasp.grasp_dofs;
    if (g.contains("joints"))
      grasp.start_joints =
          checkedJoints(numbersFromJson(g.at("joints"), "joints"), hand, where + ".joints");
  } catch (const std::exception& e) {
    throw Error(where + ": " + e.what());
  }
  return grasp;
}

// Every final grasp of a plan result, each starting at its own closed posture.
nlohmann::json simulatePlan(const std::string& file, const PhysicsScene& scene,
                            const HandModel& hand, ThreadPool& pool) {
  const nlohmann::json plan = readPlanFile(file);
  if (!plan.contains("final_grasps") || !plan["final_grasps"].is_array())
    throw Error(file + ": no \"final_grasps\" list (a plan result from 'plan --out' is needed)");
  const nlohmann::json& finals = plan["final_grasps"];
  std::vector<PhysicsGrasp> grasps;
  for (std::size_t i = 0; i < finals.size(); ++i)
    grasps.push_back(
        graspFromJson(finals[i], hand, file + ": final_grasps[" + std::to_string(i) + "]"));
  const std::vector<PhysicsResult> results =
      simulateGrasps(scene, grasps, pool, nullptr, [](std::size_t i, const PhysicsResult& r) {
        std::cerr << "grasp " << i << ": " << (r.held ? "held" : "not held: " + r.failure) << " ("
                  << r.seconds << " s)\n";
      });
  nlohmann::json out = nlohmann::json::array();
  int held = 0, closures = 0, closures_held = 0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const bool closure = finals[i].value("force_closure", false);
    held += results[i].held;
    closures += closure;
    closures_held += closure && results[i].held;
    out.push_back({{"index", i},
                   {"epsilon", finals[i].value("epsilon", 0.0)},
                   {"force_closure", closure},
                   {"physics", physicsResultJson(results[i])}});
  }
  return {{"grasps", out},
          {"held", held},
          {"force_closure", closures},
          {"force_closure_held", closures_held}};
}

}  // namespace

nlohmann::json runSimulate(const CommandLine& args) {
  std::set<std::string> accepted = physicsOptionNames();
  accepted.insert({"hand", "object", "scale", "pose", "dofs", "start-dofs", "plan", "threads"});
  args.accept(withHandFileOptions(accepted));
  if (args.has("plan") == (args.has("pose") || args.has("dofs")))
    throw UsageError{"'simulate' needs --pose and --dofs, or --plan FILE, but not both"};
  const PhysicsParameters parameters = physicsParametersArg(args);
  const auto resources = io::ResourceLocator::fromEnvironment();
  const HandModel hand = loadHandArg(args, resources);
  const ObjectModel object = loadObjectArg(args, resources);
  const PhysicsScene scene(hand, object, parameters);
  for (const std::string& w : scene.warnings()) std::cerr << "warning: " << w << "\n";
  nlohmann::json out;
  if (const auto file = args.get("plan")) {
    const long threads = args.integer("threads").value_or(0);
    if (threads < 0) throw UsageError{"--threads must be 0 (every core) or more"};
    ThreadPool pool(static_cast<int>(threads));
    out = simulatePlan(*file, scene, hand, pool);
  } else {
    if (!args.has("pose") || !args.has("dofs"))
      throw UsageError{"'simulate' needs both --pose and --dofs"};
    const Eigen::VectorXd dofs = parseDofs(args, hand);
    const Eigen::VectorXd start =
        args.has("start-dofs") ? parseDofs(args, hand, "start-dofs") : dofs;
    out = physicsResultJson(scene.simulate(parsePose(args), start, dofs));
  }
  out["parameters"] = physicsParametersJson(parameters);
  return out;
}

}  // namespace evograsp::cli
