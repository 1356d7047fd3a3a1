#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>

#include "app/cli/CommandLine.h"
#include "core/evaluation/GraspProblem.h"
#include "core/io/ResourceLocator.h"
#include "core/planners/PlanJson.h"

namespace evograsp::cli {

// --hand, --object (and --scale for bare meshes) → a ready GraspProblem. Progress on stderr.
// The object's distance field comes from the build cache (BuildCache::defaultDirectory())
// unless the flag --no-cache is given; commands calling this accept that flag.
// --contacts preset|live|auto picks the contact energy's contacts (absent: preset when the hand
// has virtual contacts, otherwise live); commands calling this accept that option.
// --hand-root, --package-path and --approach-direction are read as loadHandArg reads them.
// `fill`: FieldFill::OnDemand for commands that evaluate a few states, which then pay only for
// the part of the distance field they read.
std::unique_ptr<GraspProblem> loadProblem(const CommandLine& args, FieldFill fill = FieldFill::Now);

// The options of hand files that do not say everything (URDF): --package-path DIR[:DIR...]
// (`package://` resolves there, then in ROS_PACKAGE_PATH), --hand-root LINK and
// --approach-direction "x y z" (in the palm frame). Commands loading a hand accept them.
std::set<std::string> handFileOptionNames();
// `accepted` with the names above added.
std::set<std::string> withHandFileOptions(std::set<std::string> accepted);
// The hand --hand names (a built-in name or a file), read with those options.
HandModel loadHandArg(const CommandLine& args, const io::ResourceLocator& resources);
// --object (a built-in name or a file; --scale for bare meshes).
ObjectModel loadObjectArg(const CommandLine& args, const io::ResourceLocator& resources);

// The --contacts value, nullopt when absent (the hand's default then applies). A bare
// --contacts (energy's flag listing the terms) is not a mode. UsageError for other values.
std::optional<ContactMode> contactModeArg(const CommandLine& args);

// "--pose tx ty tz qw qx qy qz": mm and a unit quaternion (w first). A quaternion within 1e-3
// of unit length is normalised; anything else is an error, as are non-finite values.
Eigen::Isometry3d parsePose(const CommandLine& args, const std::string& option = "pose");
// "--dofs d0 d1 ...": exactly the hand's DOF count, finite and inside the DOF ranges.
// Joint values (a closed grasp's "joints") checked against the hand's joint count and limits.
Eigen::VectorXd checkedJoints(const std::vector<double>& v, const HandModel& hand,
                              const std::string& what);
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
