#include <fstream>
#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/PhysicsArgs.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/io/ResourceLocator.h"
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

// Every final grasp of a plan result, each starting at its own closed posture.
nlohmann::json simulatePlan(const std::string& file, const PhysicsScene& scene,
                            const HandModel& hand) {
  const nlohmann::json plan = readPlanFile(file);
  if (!plan.contains("final_grasps") || !plan["final_grasps"].is_array())
    throw Error(file + ": no \"final_grasps\" list (a plan result from 'plan --out' is needed)");
  nlohmann::json grasps = nlohmann::json::array();
  int held = 0, closures = 0, closures_held = 0;
  for (std::size_t i = 0; i < plan["final_grasps"].size(); ++i) {
    const nlohmann::json& g = plan["final_grasps"][i];
    const std::string where = file + ": final_grasps[" + std::to_string(i) + "]";
    Eigen::Isometry3d X_OH;
    Eigen::VectorXd dofs, joints;
    try {
      X_OH = poseFromJson(g.at("pose"));
      dofs = checkedDofs(numbersFromJson(g.at("dofs"), "dofs"), hand, where + ".dofs");
      if (g.contains("joints"))
        joints = checkedJoints(numbersFromJson(g.at("joints"), "joints"), hand, where + ".joints");
    } catch (const std::exception& e) {
      throw Error(where + ": " + e.what());
    }
    const PhysicsResult r = scene.simulate(X_OH, dofs, dofs, joints.size() ? &joints : nullptr);
    const bool closure = g.value("force_closure", false);
    held += r.held;
    closures += closure;
    closures_held += closure && r.held;
    grasps.push_back({{"index", i},
                      {"epsilon", g.value("epsilon", 0.0)},
                      {"force_closure", closure},
                      {"physics", physicsResultJson(r)}});
    std::cerr << "grasp " << i << ": " << (r.held ? "held" : "not held: " + r.failure) << " ("
              << r.seconds << " s)\n";
  }
  return {{"grasps", grasps},
          {"held", held},
          {"force_closure", closures},
          {"force_closure_held", closures_held}};
}

}  // namespace

nlohmann::json runSimulate(const CommandLine& args) {
  std::set<std::string> accepted = physicsOptionNames();
  accepted.insert({"hand", "object", "scale", "pose", "dofs", "start-dofs", "plan"});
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
    out = simulatePlan(*file, scene, hand);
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
