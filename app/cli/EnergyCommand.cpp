#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/energy/ContactEnergy.h"
#include "core/evaluation/PreGraspEvaluator.h"

namespace evograsp::cli {

nlohmann::json runEnergy(const CommandLine& args) {
  args.accept({"hand", "object", "scale", "state", "pose", "dofs"}, {"contacts"});
  const bool by_state = args.has("state");
  if (by_state == (args.has("pose") || args.has("dofs")))
    throw UsageError{"'energy' needs either --state or both --pose and --dofs"};
  if (!by_state && !(args.has("pose") && args.has("dofs")))
    throw UsageError{"'energy' needs both --pose and --dofs"};

  const auto problem = loadProblem(args);
  const HandModel& hand = problem->hand();
  const SearchSpace& space = problem->space();

  Eigen::Isometry3d X_OH;
  Eigen::VectorXd dofs(hand.dofCount());
  std::vector<double> state(static_cast<std::size_t>(space.size()));
  if (by_state) {
    state = parseState(args, space);
    X_OH = space.handPose(state.data());
    space.dofValues(state.data(), dofs);
  } else {
    X_OH = parsePose(args);
    dofs = parseDofs(args, hand);
    space.stateFromPose(X_OH, dofs, state.data());
  }

  EvaluationScratch scratch(*problem);
  const Evaluation e = evaluatePose(*problem, X_OH, dofs, scratch);
  // The exact report visits every pair (no culling) so the list is complete.
  const CollisionReport report =
      problem->collision().report(X_OH, scratch.hand.X_HL, scratch.collision);

  nlohmann::json colliding = nlohmann::json::array();
  for (int l = 0; l < hand.linkCount(); ++l) {
    const std::uint64_t bit = std::uint64_t{1} << l;
    if ((report.with_object | report.with_hand) & bit)
      colliding.push_back(hand.links[static_cast<std::size_t>(l)].name);
  }
  nlohmann::json result = {
      {"legal", e.legal},
      {"energy", e.legal ? nlohmann::json(contactEnergy(hand.virtual_contacts, X_OH,
                                                         scratch.hand.X_HL,
                                                         problem->distanceField()))
                         : nlohmann::json(nullptr)},
      {"colliding_links", colliding},
      {"collides_with_object", report.with_object != 0},
      {"self_collision", report.with_hand != 0},
      {"pose", poseJson(X_OH)},
      {"dofs", vectorJson(dofs)},
      {"state", state},
      {"state_variables", nlohmann::json::array()}};
  for (const auto& r : space.ranges()) result["state_variables"].push_back(r.name);
  if (e.legal != !report.any())
    throw Error("internal: culled and exact collision checks disagree for this pose");
  if (args.flag("contacts")) {
    nlohmann::json terms = nlohmann::json::array();
    for (const VirtualContact& c : hand.virtual_contacts) {
      const Eigen::Isometry3d X_OL = X_OH * scratch.hand.X_HL[static_cast<std::size_t>(c.link)];
      const Eigen::Vector3d p = X_OL * c.p_L;
      const ContactTerm t =
          contactTerm(p, X_OL.linear() * c.n_L, problem->distanceField().closest(p).point);
      terms.push_back({{"link", hand.links[static_cast<std::size_t>(c.link)].name},
                       {"point", {p.x(), p.y(), p.z()}},
                       {"distance", t.distance},
                       {"alignment", t.alignment},
                       {"energy", t.energy}});
    }
    result["contacts"] = terms;
  }
  return result;
}

}  // namespace evograsp::cli
