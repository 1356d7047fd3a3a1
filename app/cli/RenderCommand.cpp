// evograsp-cli render: one hand placement on the object, as a PNG made without any display.
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "app/cli/SizeArg.h"
#include "core/Errors.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/kinematics/HandState.h"
#include "render/GraspScene.h"
#include "render/OffscreenRenderer.h"

namespace evograsp::cli {

namespace {

struct Placement {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs;
  std::string source;
  std::optional<double> energy;  // known when it comes from a plan
};

// Far enough above the object to show both whole, the approach direction pointing down at it.
Placement defaultPlacement(const GraspProblem& problem) {
  const HandModel& hand = problem.hand();
  Placement p;
  p.source = "default";
  p.dofs.resize(hand.dofCount());
  for (int i = 0; i < hand.dofCount(); ++i)
    p.dofs[i] = hand.dofs[static_cast<std::size_t>(i)].default_value;
  hand.clampDofs(p.dofs);
  const Aabb box = boundingBox(problem.object().mesh);
  Eigen::Isometry3d X_OA = Eigen::Isometry3d::Identity();
  X_OA.linear() = Eigen::AngleAxisd(EIGEN_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  X_OA.translation() = box.center() + Eigen::Vector3d(0, 0, 300);
  p.X_OH = X_OA * hand.X_HA.inverse();
  return p;
}

nlohmann::json readSession(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw LoadError(file, "", "cannot read the session file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw LoadError(file, "", std::string("not a JSON plan result: ") + e.what());
  }
}

// The best pre-grasp of a plan written by `evograsp-cli plan --out`.
Placement sessionPlacement(const std::string& file, const nlohmann::json& j,
                           const GraspProblem& problem) {
  const auto fail = [&](const std::string& what) { throw LoadError(file, "", what); };
  if (!j.is_object() || !j.contains("best") || !j["best"].is_array())
    fail("no 'best' list; expected the output of 'evograsp-cli plan --out'");
  if (j["best"].empty()) fail("the plan found no grasp ('best' is empty)");
  const nlohmann::json& best = j["best"][0];
  if (!best.is_object() || !best.contains("pose") || !best.contains("dofs"))
    fail("best[0] needs 'pose' {t_mm, q_wxyz} and 'dofs'");
  const HandModel& hand = problem.hand();
  Placement p;
  try {
    p.X_OH = poseFromJson(best["pose"]);
    const auto d = numbersFromJson(best["dofs"], "dofs");
    if (static_cast<int>(d.size()) != hand.dofCount())
      fail("best[0].dofs must be an array of " + std::to_string(hand.dofCount()) + " numbers");
    p.dofs = Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()));
  } catch (const InvalidArgument& e) {
    fail(std::string("best[0].") + e.what());
  }
  if (j.contains("hand") && j["hand"].is_string() && j["hand"].get<std::string>() != hand.name)
    std::cerr << "warning: " << file << " was planned for hand '" << j["hand"].get<std::string>()
              << "', rendering it on '" << hand.name << "'\n";

  p.source = "session";
  // The plan prints DOFs with limited precision; a hair outside a limit is not an error.
  hand.clampDofs(p.dofs);
  if (best.contains("energy") && best["energy"].is_number())
    p.energy = best["energy"].get<double>();
  return p;
}

// From the object toward the hand, turned about 50° sideways: the hand stays in front of the
// object and both keep their depth.
void lookAtHand(const Eigen::Vector3d& object_centre, const Eigen::Vector3d& hand_centre,
                render::RenderOptions& options) {
  Eigen::Vector3d toward = hand_centre - object_centre;
  if (toward.norm() < 1e-6) toward = Eigen::Vector3d::UnitZ();
  toward.normalize();
  Eigen::Index k = 0;
  toward.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d a = toward.cross(Eigen::Vector3d::Unit(k)).normalized();
  const Eigen::Vector3d b = toward.cross(a);
  // Off every axis of a symmetric hand so that no finger hides behind another.
  const Eigen::Vector3d side = 0.85 * a + 0.53 * b;
  const Eigen::Vector3d direction = (toward + 1.1 * side).normalized();
  options.view_direction = direction;
  // The hand at the top of the picture, as one sees a hand reaching for something.
  options.up = toward - toward.dot(direction) * direction;
}

}  // namespace

nlohmann::json runRender(const CommandLine& args) {
  args.accept(withHandFileOptions({"hand", "object", "scale", "pose", "dofs", "state", "session",
                                   "out", "size", "label", "contacts"}),
              {"virtual-contacts", "no-cache"});
  const int sources =
      int(args.has("pose") || args.has("dofs")) + int(args.has("state")) + int(args.has("session"));
  if (sources > 1) throw UsageError{"'render' takes one of --pose/--dofs, --state or --session"};
  if (args.has("pose") != args.has("dofs"))
    throw UsageError{"'render' needs both --pose and --dofs"};
  const std::string out = args.required("out");
  render::RenderOptions options;
  if (const auto size = args.get("size"))
    std::tie(options.width, options.height) = parseSize(*size, "size");
  // Mistakes that do not need the models are reported before the (slow) problem build.
  const std::filesystem::path out_dir = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(out_dir))
    throw Error("cannot write '" + out + "': folder " + out_dir.string() + " does not exist");
  const auto session_file = args.get("session");
  const nlohmann::json session = session_file ? readSession(*session_file) : nlohmann::json();

  const auto problem = loadProblem(args, FieldFill::OnDemand);
  const HandModel& hand = problem->hand();
  const SearchSpace& space = problem->space();
  Placement placement;
  if (args.has("pose")) {
    placement.X_OH = parsePose(args);
    placement.dofs = parseDofs(args, hand);
    placement.source = "pose";
  } else if (args.has("state")) {
    const std::vector<double> state = parseState(args, space);
    placement.X_OH = space.handPose(state.data());
    placement.dofs.resize(hand.dofCount());
    space.dofValues(state.data(), placement.dofs);
    placement.source = "state";
  } else if (session_file) {
    placement = sessionPlacement(*session_file, session, *problem);
  } else {
    placement = defaultPlacement(*problem);
  }

  EvaluationScratch scratch(*problem);
  setDofValues(hand, placement.dofs, scratch.hand);
  const bool colliding =
      problem->collision().report(placement.X_OH, scratch.hand.X_HL, scratch.collision).any();

  render::GraspScene scene(hand, problem->object());
  scene.setHand(placement.X_OH, scratch.hand.X_HL);
  scene.setHandColliding(colliding);
  if (args.flag("virtual-contacts"))
    scene.setVirtualContactsFromHand(placement.X_OH, scratch.hand.X_HL);
  std::string label = hand.name + " / " + problem->object().name;
  if (placement.energy) {
    std::ostringstream s;
    s << label << "   best pre-grasp, E = " << *placement.energy;
    label = s.str();
  }
  if (colliding) label += "   (colliding)";
  scene.setLabel(args.get("label").value_or(label));
  scene.setLabelPixelSize(16.0f * static_cast<float>(options.supersample));

  const Aabb object_box = boundingBox(problem->object().mesh);
  Eigen::Vector3d palm_centre = placement.X_OH * boundingBox(hand.links[0].mesh).center();
  lookAtHand(object_box.center(), palm_centre, options);
  options.fit = scene.content();
  std::string error;
  if (!render::renderToPng(scene.root(), options, out, error)) throw Error(error);
  std::cerr << "rendered " << options.width << "x" << options.height << " to " << out << "\n";
  return {{"out", out},
          {"width", options.width},
          {"height", options.height},
          {"hand", hand.name},
          {"object", problem->object().name},
          {"contact_mode", contactModeName(problem->contactMode())},
          {"placement", placement.source},
          {"pose", poseJson(placement.X_OH)},
          {"dofs", vectorJson(placement.dofs)},
          {"colliding", colliding}};
}

}  // namespace evograsp::cli
