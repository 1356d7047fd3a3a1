#pragma once

#include <memory>

#include "core/evaluation/GraspProblem.h"
#include "core/planners/Objective.h"
#include "core/planners/PlanRequest.h"
#include "core/planners/Planner.h"

namespace evograsp {

// The objective named by `energy` ("contact" or "final"); throws InvalidArgument otherwise.
std::unique_ptr<Objective> makeObjective(const std::string& energy, const GraspProblem& problem);

// The planner named by request.planner over `space`, minimising `objective` (both must outlive
// it). The request is resolved first, so its checks apply.
std::unique_ptr<Planner> makePlanner(const PlanRequest& request, const SearchSpace& space,
                                     Objective& objective, double object_max_radius);

// A whole plan: the search in `space` (the problem's own by default), then the final-grasp
// stage on its best list. A stopped run still carries its best list through the final stage.
// `seconds` counts both; `final_seconds` the final stage alone.
PlanResult plan(const GraspProblem& problem, const SearchSpace& space, const PlanRequest& request,
                PlanObserver* observer = nullptr, const StopToken* stop = nullptr);
inline PlanResult plan(const GraspProblem& problem, const PlanRequest& request,
                       PlanObserver* observer = nullptr, const StopToken* stop = nullptr) {
  return plan(problem, problem.space(), request, observer, stop);
}

}  // namespace evograsp
