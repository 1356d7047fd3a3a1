#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/CommandLine.h"
#include "core/evaluation/GraspProblem.h"
#include "core/planners/PlanJson.h"

namespace evograsp::cli {

// --hand, --object (and --scale for bare meshes) → a ready GraspProblem. Progress on stderr.
// The object's distance field comes from the build cache (BuildCache::defaultDirectory())
// unless the flag --no-cache is given; commands calling this accept that flag.
// --contacts preset|live|auto picks the contact energy's contacts (absent: preset when the hand
// has virtual contacts, otherwise live); commands calling this accept that option.
std::unique_ptr<GraspProblem> loadProblem(const CommandLine& args);

// The --contacts value, nullopt when absent (the hand's default then applies). A bare
// --contacts (energy's flag listing the terms) is not a mode. UsageError for other values.
std::optional<ContactMode> contactModeArg(const CommandLine& args);

// "--pose tx ty tz qw qx qy qz": mm and a unit quaternion (w first). A quaternion within 1e-3
// of unit length is normalised; anything else is an error, as are non-finite values.
Eigen::Isometry3d parsePose(const CommandLine& args, const std::string& option = "pose");
// "--dofs d0 d1 ...": exactly the hand's DOF count, finite and inside the DOF ranges.
Eigen::VectorXd parseDofs(const CommandLine& args, const HandModel& hand,
                          const std::string& option = "dofs");
// "--state v0 v1 ...": a chromosome of the problem's search space, checked against its ranges.
std::vector<double> parseState(const CommandLine& args, const SearchSpace& space,
                               const std::string& option = "state");

// The checks behind parseDofs and parseState, for values from elsewhere (a --states line);
// `what` names the values in errors.
Eigen::VectorXd checkedDofs(const std::vector<double>& v, const HandModel& hand,
                            const std::string& what);
std::vector<double> checkedState(std::vector<double> v, const SearchSpace& space,
                                 const std::string& what);

}  // namespace evograsp::cli
