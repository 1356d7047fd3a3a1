#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/Errors.h"
#include "core/evaluation/GraspProblem.h"

namespace evograsp::cli {

// One hand placement from a line of a --states file, in both spellings.
struct StatePlacement {
  Eigen::Isometry3d X_OH = Eigen::Isometry3d::Identity();
  Eigen::VectorXd dofs;
  std::vector<double> state;
  // A closed grasp's joint values (a final grasp's "joints"), which the DOFs alone do not give
  // once breakaway joints have stopped; empty: the joints follow the DOFs.
  Eigen::VectorXd joints;
};

// A line is a JSON array (a state of the search space), or an object with "state" (which wins
// when present, so a plan's best entries and final grasps give their pre-grasp) or with "pose"
// ({"t_mm", "q_wxyz"} or 7 numbers) and "dofs", optionally "joints". Other fields are ignored, so
// the output of energy or plan can be fed back. Throws InvalidArgument naming what is wrong.
StatePlacement parseStatePlacement(const nlohmann::json& line, const GraspProblem& problem);

// `--states FILE` ("-": standard input): for each non-blank line in order, writes one compact
// JSON line to `out`, the object `evaluate` returns with "line" (the 1-based line number) added,
// or, for a line that does not parse or is out of range, {"line": n, "error": "FILE:n: ..."};
// the other lines go on. Returns how many lines failed. Throws LoadError when the file cannot
// be opened.
// Thrown after a --states run in which some lines failed, so the exit status is 1 although every
// line has its output.
class LinesFailed : public Error {
 public:
  LinesFailed(const std::string& file, std::size_t count)
      : Error((file == "-" ? std::string("<stdin>") : file) + ": " + std::to_string(count) +
              (count == 1 ? " line" : " lines") + " failed (see their \"error\" on stdout)") {}
};

std::size_t runStatesFile(const std::string& file, const GraspProblem& problem,
                          const std::function<nlohmann::json(const StatePlacement&)>& evaluate,
                          std::ostream& out);

}  // namespace evograsp::cli
