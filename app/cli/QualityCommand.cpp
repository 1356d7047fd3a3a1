#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/grasp/FinalGrasp.h"

namespace evograsp::cli {

nlohmann::json runQuality(const CommandLine& args) {
  args.accept({"hand", "object", "scale", "pose", "dofs", "state", "approach-mm"},
              {"no-approach", "no-close", "point-contacts"});
  const auto problem = loadProblem(args);
  const HandModel& hand = problem->hand();
  Eigen::Isometry3d X_OH;
  Eigen::VectorXd dofs(hand.dofCount());
  if (args.has("state")) {
    const auto state = parseState(args, problem->space());
    X_OH = problem->space().handPose(state.data());
    problem->space().dofValues(state.data(), dofs);
  } else {
    if (!args.has("pose") || !args.has("dofs"))
      throw UsageError{"'quality' needs --pose and --dofs (or --state)"};
    X_OH = parsePose(args);
    dofs = parseDofs(args, hand);
  }
  FinalGraspOptions options;
  options.execution.approach = !args.flag("no-approach");
  options.execution.close = !args.flag("no-close");
  if (const auto d = args.number("approach-mm")) {
    if (*d < 0) throw InvalidArgument("--approach-mm must not be negative");
    options.execution.approach_distance_mm = *d;
  }
  options.contacts.soft_fingers = !args.flag("point-contacts");

  EvaluationScratch scratch(*problem);
  GraspWrenchSpace wrench_space;
  const FinalGrasp f = evaluateFinalGrasp(*problem, X_OH, dofs, options, scratch, wrench_space);

  nlohmann::json result = finalGraspJson(f, hand);
  result["joint_values"] = vectorJson(f.grasp.joint_values);
  result["pre_grasp_collides"] = f.grasp.pre_grasp_collides;
  result["approach_mm"] = f.grasp.approach_mm;
  result["approach_made_contact"] = f.grasp.approach_made_contact;
  result["wrench_count"] = f.quality.wrench_count;
  std::string note = f.grasp.note;
  if (problem->objectInverted())
    note += std::string(note.empty() ? "" : "; ") +
            "the object's mesh is inside out (faces point inward); contact normals were flipped";
  if (!f.quality.note.empty()) note += std::string(note.empty() ? "" : "; ") + f.quality.note;
  result["note"] = note;
  return result;
}

}  // namespace evograsp::cli
