#include "app/cli/StatesFile.h"

#include <fstream>
#include <iostream>

#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/planners/PlanJson.h"

namespace evograsp::cli {

StatePlacement parseStatePlacement(const nlohmann::json& line, const GraspProblem& problem) {
  const SearchSpace& space = problem.space();
  StatePlacement p;
  p.dofs.resize(problem.hand().dofCount());
  const nlohmann::json* state = line.is_array() ? &line : nullptr;
  if (line.is_object() && line.contains("state")) state = &line.at("state");
  if (state) {
    p.state = checkedState(numbersFromJson(*state, "state"), space, "state");
    p.X_OH = space.handPose(p.state.data());
    space.dofValues(p.state.data(), p.dofs);
    return p;
  }
  if (!line.is_object() || !line.contains("pose") || !line.contains("dofs"))
    throw InvalidArgument(
        "expected a state array, {\"state\": [...]} or {\"pose\": ..., \"dofs\": [...]}");
  p.X_OH = poseFromJson(line.at("pose"));
  p.dofs = checkedDofs(numbersFromJson(line.at("dofs"), "dofs"), problem.hand(), "dofs");
  if (line.contains("joints"))
    p.joints =
        checkedJoints(numbersFromJson(line.at("joints"), "joints"), problem.hand(), "joints");
  p.state.resize(static_cast<std::size_t>(space.size()));
  space.stateFromPose(p.X_OH, p.dofs, p.state.data());
  return p;
}

std::size_t runStatesFile(const std::string& file, const GraspProblem& problem,
                          const std::function<nlohmann::json(const StatePlacement&)>& evaluate,
                          std::ostream& out) {
  std::ifstream opened;
  if (file != "-") {
    opened.open(file);
    if (!opened) throw LoadError(file, "", "cannot read the states file");
  }
  std::istream& in = file == "-" ? std::cin : opened;
  const std::string name = file == "-" ? "<stdin>" : file;
  std::size_t failed = 0;
  std::string text;
  for (long number = 1; std::getline(in, text); ++number) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json result;
    bool ok = false;
    try {
      result = evaluate(parseStatePlacement(nlohmann::json::parse(text), problem));
      ok = true;
    } catch (const nlohmann::json::exception& e) {
      result = {{"error", name + ":" + std::to_string(number) + ": not JSON: " + e.what()}};
    } catch (const Error& e) {
      result = {{"error", name + ":" + std::to_string(number) + ": " + e.what()}};
    }
    if (!ok) ++failed;
    result["line"] = number;
    out << result.dump() << "\n";
  }
  out.flush();
  return failed;
}

}  // namespace evograsp::cli
