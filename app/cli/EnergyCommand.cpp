#include <iostream>

#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "app/cli/StatesFile.h"
#include "core/Errors.h"
#include "core/energy/ContactEnergy.h"
#include "core/energy/LiveContactEnergy.h"
#include "core/evaluation/PreGraspEvaluator.h"

namespace evograsp::cli {

namespace {

nlohmann::json energyJson(const GraspProblem& problem, const StatePlacement& p, bool contacts,
                          EvaluationScratch& scratch) {
  const HandModel& hand = problem.hand();
  const Evaluation e = p.joints.size() > 0
                           ? evaluateJoints(problem, p.X_OH, p.dofs, p.joints, scratch)
                           : evaluatePose(problem, p.X_OH, p.dofs, scratch);
  // The exact report visits every pair (no culling) so the list is complete.
  const CollisionReport report =
      problem.collision().report(p.X_OH, scratch.hand.X_HL, scratch.collision);

  nlohmann::json colliding = nlohmann::json::array();
  for (int l = 0; l < hand.linkCount(); ++l) {
    const std::uint64_t bit = std::uint64_t{1} << l;
    if ((report.with_object | report.with_hand) & bit)
      colliding.push_back(hand.links[static_cast<std::size_t>(l)].name);
  }
  nlohmann::json result = {
      {"legal", e.legal},
      {"energy", e.legal ? nlohmann::json(preGraspEnergy(problem, p.X_OH, scratch))
                         : nlohmann::json(nullptr)},
      {"contact_mode", contactModeName(problem.contactMode())},
      {"colliding_links", colliding},
      {"collides_with_object", report.with_object != 0},
      {"self_collision", report.with_hand != 0},
      {"pose", poseJson(p.X_OH)},
      {"dofs", vectorJson(p.dofs)},
      {"joints", vectorJson(scratch.hand.joint_values)},
      {"state", p.state},
      {"state_variables", nlohmann::json::array()}};
  for (const auto& r : problem.space().ranges()) result["state_variables"].push_back(r.name);
  if (e.legal != !report.any())
    throw Error("internal: culled and exact collision checks disagree for this pose");
  if (contacts) {
    nlohmann::json terms = nlohmann::json::array();
    const auto addTerm = [&](int link, const ContactTerm& t) {
      terms.push_back({{"link", hand.links[static_cast<std::size_t>(link)].name},
                       {"point", {t.point_O.x(), t.point_O.y(), t.point_O.z()}},
                       {"distance", t.distance},
                       {"alignment", t.alignment},
                       {"energy", t.energy}});
    };
    if (problem.contactMode() == ContactMode::Live)
      for (const LiveContact& c :
           liveContacts(problem.collision(), p.X_OH, scratch.hand.X_HL, scratch.live_contacts))
        addTerm(c.link, c.term);
    for (const VirtualContact& c : problem.contactMode() == ContactMode::Live
                                       ? std::vector<VirtualContact>()
                                       : hand.virtual_contacts) {
      const Eigen::Isometry3d X_OL = p.X_OH * scratch.hand.X_HL[static_cast<std::size_t>(c.link)];
      const Eigen::Vector3d point = X_OL * c.p_L;
      addTerm(c.link, contactTerm(point, X_OL.linear() * c.n_L,
                                  problem.distanceField().closest(point).point));
    }
    result["contacts"] = terms;
  }
  return result;
}

}  // namespace

nlohmann::json runEnergy(const CommandLine& args) {
  // --contacts MODE picks the contacts; a bare --contacts (or --contact-terms) lists the terms.
  args.accept(withHandFileOptions({"hand", "object", "scale", "state", "pose", "dofs", "joints",
                                   "states", "contacts"}),
              {"contacts", "contact-terms", "no-cache"});
  const bool by_state = args.has("state");
  const bool by_file = args.has("states");
  if (int(by_state) + int(args.has("pose") || args.has("dofs")) + int(by_file) != 1)
    throw UsageError{"'energy' needs one of --state, --pose with --dofs, or --states FILE"};
  if (!by_state && !by_file && !(args.has("pose") && args.has("dofs")))
    throw UsageError{"'energy' needs both --pose and --dofs"};
  if (args.has("joints") && !args.has("pose"))
    throw UsageError{"'energy' takes --joints with --pose and --dofs"};

  const auto problem = loadProblem(args, FieldFill::OnDemand);
  EvaluationScratch scratch(*problem);
  const bool contacts = args.flag("contacts") || args.flag("contact-terms");
  if (by_file) {
    const std::string file = args.required("states");
    const std::size_t failed = runStatesFile(
        file, *problem,
        [&](const StatePlacement& p) { return energyJson(*problem, p, contacts, scratch); },
        std::cout);
    if (failed > 0) throw LinesFailed(file, failed);
    return nlohmann::json(nlohmann::json::value_t::discarded);
  }

  StatePlacement p;
  p.dofs.resize(problem->hand().dofCount());
  const SearchSpace& space = problem->space();
  if (by_state) {
    p.state = parseState(args, space);
    p.X_OH = space.handPose(p.state.data());
    space.dofValues(p.state.data(), p.dofs);
  } else {
    p.X_OH = parsePose(args);
    p.dofs = parseDofs(args, problem->hand());
    if (args.has("joints"))
      p.joints = checkedJoints(*args.numbers("joints"), problem->hand(), "--joints");
    p.state.resize(static_cast<std::size_t>(space.size()));
    space.stateFromPose(p.X_OH, p.dofs, p.state.data());
  }
  return energyJson(*problem, p, contacts, scratch);
}

}  // namespace evograsp::cli
