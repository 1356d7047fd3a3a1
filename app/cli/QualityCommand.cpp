#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "app/cli/StatesFile.h"
#include "core/Errors.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/grasp/FinalGrasp.h"

namespace evograsp::cli {

namespace {

nlohmann::json qualityJson(const GraspProblem& problem, const StatePlacement& p,
                           const FinalGraspOptions& options, EvaluationScratch& scratch,
                           GraspWrenchSpace& wrench_space) {
  const FinalGrasp f = evaluateFinalGrasp(problem, p.X_OH, p.dofs, options, scratch, wrench_space);
  nlohmann::json result = finalGraspJson(f, problem.hand());
  result["joint_values"] = vectorJson(f.grasp.joint_values);
  // The closed posture touches the object without entering it (the same test as `energy`).
  result["legal"] =
      !f.grasp.pre_grasp_collides &&
      evaluateJoints(problem, f.grasp.X_OH, f.grasp.dofs, f.grasp.joint_values, scratch).legal;
  result["pre_grasp_collides"] = f.grasp.pre_grasp_collides;
  result["approach_mm"] = f.grasp.approach_mm;
  result["approach_made_contact"] = f.grasp.approach_made_contact;
  result["wrench_count"] = f.quality.wrench_count;
  std::string note = f.grasp.note;
  if (problem.objectInverted())
    note += std::string(note.empty() ? "" : "; ") +
            "the object's mesh is inside out (faces point inward); contact normals were flipped";
  if (!f.quality.note.empty()) note += std::string(note.empty() ? "" : "; ") + f.quality.note;
  result["note"] = note;
  result["contact_mode"] = contactModeName(problem.contactMode());
  return result;
}

}  // namespace

nlohmann::json runQuality(const CommandLine& args) {
  args.accept(withHandFileOptions({"hand", "object", "scale", "pose", "dofs", "state", "states",
                                   "approach-mm", "contacts"}),
              {"no-approach", "no-close", "point-contacts", "no-cache"});
  const bool by_file = args.has("states");
  if (by_file && (args.has("state") || args.has("pose") || args.has("dofs")))
    throw UsageError{"'quality' takes --states FILE or one placement, not both"};
  if (!by_file && !args.has("state") && (!args.has("pose") || !args.has("dofs")))
    throw UsageError{"'quality' needs --pose and --dofs (or --state, or --states FILE)"};
  FinalGraspOptions options;
  options.execution.approach = !args.flag("no-approach");
  options.execution.close = !args.flag("no-close");
  if (const auto d = args.number("approach-mm")) {
    if (*d < 0) throw InvalidArgument("--approach-mm must not be negative");
    options.execution.approach_distance_mm = *d;
  }
  options.contacts.soft_fingers = !args.flag("point-contacts");

  const auto problem = loadProblem(args, FieldFill::OnDemand);
  EvaluationScratch scratch(*problem);
  GraspWrenchSpace wrench_space;
  if (by_file) {
    const std::string file = args.required("states");
    const std::size_t failed = runStatesFile(
        file, *problem,
        [&](const StatePlacement& p) {
          return qualityJson(*problem, p, options, scratch, wrench_space);
        },
        std::cout);
    if (failed > 0) throw LinesFailed(file, failed);
    return nlohmann::json(nlohmann::json::value_t::discarded);
  }

  StatePlacement p;
  p.dofs.resize(problem->hand().dofCount());
  if (args.has("state")) {
    p.state = parseState(args, problem->space());
    p.X_OH = problem->space().handPose(p.state.data());
    problem->space().dofValues(p.state.data(), p.dofs);
  } else {
    p.X_OH = parsePose(args);
    p.dofs = parseDofs(args, problem->hand());
  }
  return qualityJson(*problem, p, options, scratch, wrench_space);
}

}  // namespace evograsp::cli
