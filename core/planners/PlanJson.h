#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/evaluation/GraspProblem.h"
#include "core/planners/PlanRequest.h"
#include "core/planners/PlanTypes.h"

namespace evograsp {

// The one spelling of plans in JSON, shared by `evograsp-cli` and the GUI's saved sessions.
// Energies that never became finite are written as null.

// {"t_mm": [x, y, z], "q_wxyz": [w, x, y, z]} with w >= 0, so equal poses compare equal.
nlohmann::json poseJson(const Eigen::Isometry3d& X);
// The inverse: {"t_mm", "q_wxyz"} (or the 7 numbers "tx ty tz qw qx qy qz" as an array), finite,
// the quaternion within 1e-3 of unit length (then normalised). Throws InvalidArgument naming
// the bad part.
Eigen::Isometry3d poseFromJson(const nlohmann::json& j);
// A pose from its 7 numbers, checked as above; `what` names them in errors ("--pose").
Eigen::Isometry3d poseFromValues(const std::vector<double>& v, const std::string& what);
nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v);
// An array of finite numbers; throws InvalidArgument naming `what` otherwise.
std::vector<double> numbersFromJson(const nlohmann::json& j, const std::string& what);

// Each contact: link name, point, normal (the object's outward normal), mu, model.
nlohmann::json contactsJson(const std::vector<GraspContact>& contacts, const HandModel& hand);
// Best first: energy, state, pose and DOFs.
nlohmann::json bestListJson(const std::vector<ScoredState>& best, const SearchSpace& space);
// The energies and states back (null energies as +inf); pose and DOFs follow from the state.
// Throws InvalidArgument naming the bad entry.
std::vector<ScoredState> bestListFromJson(const nlohmann::json& j);
// One final grasp: pose and dofs (after closing), contacts, epsilon, volume, force_closure,
// energy (Q_final).
nlohmann::json finalGraspJson(const FinalGrasp& grasp, const HandModel& hand);
// Each as above, with rank, best_index, state (its pre-grasp) and pre_grasp_energy.
nlohmann::json finalGraspsJson(const std::vector<RankedFinalGrasp>& grasps, const HandModel& hand);
// evaluations, best, online, offline; at most max_points evenly spread points with the last one
// (0: all of them).
nlohmann::json curvesJson(const PerformanceCurves& curves, std::size_t max_points = 0);
PerformanceCurves curvesFromJson(const nlohmann::json& j);

// The "parameters" object: the chosen planner's parameters and the shared ones (energy, random,
// threads, time_limit, max_evaluations, ranges, final_grasps). With `every_planner`, the other
// planners' parameters too, so a saved session restores the whole dialog.
nlohmann::json planParametersJson(const PlanRequest& request, const SearchSpace& space,
                                  bool every_planner = false);
// The inverse; absent fields keep their defaults. Throws InvalidArgument naming a bad value.
PlanRequest planRequestFromJson(const std::string& planner, const nlohmann::json& parameters,
                                std::uint64_t seed);

// A finished plan's results under the plan document's names: the counters, best_energy, best and
// curves (at most max_curve_points, 0: all). planResultJson and the GUI's saved sessions both
// write them through this.
void writePlanResults(const PlanResult& result, const SearchSpace& space, nlohmann::json& out,
                      std::size_t max_curve_points = 0);
// The inverse: counters (absent ones 0), best and curves (when present). Planner and seed are the
// caller's (a session knows its defaults). Throws InvalidArgument naming a bad field.
PlanResult planResultsFromJson(const nlohmann::json& j);

// `evograsp-cli plan`'s document for a finished plan.
nlohmann::json planResultJson(const PlanResult& result, const PlanRequest& request,
                              const GraspProblem& problem, const SearchSpace& space);

}  // namespace evograsp
