#include "core/planners/Planning.h"

#include <algorithm>

#include "core/Errors.h"
#include "core/parallel/ThreadPool.h"
#include "core/planners/FinalGraspObjective.h"

namespace evograsp {

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {"evo", "ga", "sa", "random"};
  return names;
}

const std::vector<std::string>& energyNames() {
  static const std::vector<std::string> names = {"contact", "final"};
  return names;
}

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return out;
}

void requireName(const std::string& what, const std::string& name,
                 const std::vector<std::string>& names) {
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InvalidArgument("unknown " + what + " '" + name + "' (expected " + joined(names) + ")");
}

}  // namespace

PlanRequest resolved(const PlanRequest& request, const SearchSpace& space) {
  PlanRequest r = request;
  requireName("planner", r.planner, plannerNames());
  requireName("energy", r.energy, energyNames());
  const Termination& t = r.termination;
  if (t.max_generations < 0 || t.max_steps < 0 || t.max_evaluations < 0 || !(t.time_limit_s >= 0))
    throw InvalidArgument(
        "limits (generations, steps, evaluations, time limit) must not be negative");
  if (r.best_list_size < 1)
    throw InvalidArgument("the best list needs room for at least one state");
  if (r.final_stage.count < 0)
    throw InvalidArgument("the number of final grasps must not be negative, got " +
                          std::to_string(r.final_stage.count));
  if (!(r.final_stage.min_distance_mm >= 0) || !(r.final_stage.min_angle_rad >= 0))
    throw InvalidArgument("final grasps: the distinctness distance and angle must not be negative");

  r.genetic.threads = r.random_search.threads = r.evo.threads = r.threads;
  r.genetic.random = r.annealing.random = r.random_search.random = r.evo.random =
      r.evo.annealing.random = r.random;
  r.genetic.best_list_size = r.annealing.best_list_size = r.random_search.best_list_size =
      r.evo.annealing.best_list_size = r.best_list_size;
  const bool limited = t.max_generations || t.max_evaluations || t.time_limit_s > 0;
  if (r.planner == "ga") {
    if (!limited) r.termination.max_generations = kThesisGenerations;
    validate(r.genetic, space);
  } else if (r.planner == "sa") {
    if (t.max_steps > 0) r.annealing.max_steps = t.max_steps;
    validate(r.annealing, space);
  } else if (r.planner == "random") {
    if (t.max_evaluations > 0) r.random_search.samples = t.max_evaluations;
    if (r.random_search.samples < 1)
      throw InvalidArgument("random planner: samples must be positive");
  } else {
    if (t.max_steps > 0) r.evo.steps = t.max_steps;
    validate(r.evo, space);
  }
  return r;
}

std::unique_ptr<Objective> makeObjective(const std::string& energy, const GraspProblem& problem) {
  requireName("energy", energy, energyNames());
  if (energy == "final") return std::make_unique<FinalGraspObjective>(problem);
  return std::make_unique<ContactEnergyObjective>(problem);
}

std::unique_ptr<Planner> makePlanner(const PlanRequest& request, const SearchSpace& space,
                                     Objective& objective, double radius) {
  const PlanRequest r = resolved(request, space);
  if (r.planner == "ga")
    return std::make_unique<GeneticPlanner>(space, objective, r.genetic, r.termination, radius);
  if (r.planner == "sa")
    return std::make_unique<AnnealingPlanner>(space, objective, r.annealing, r.termination, radius);
  if (r.planner == "random")
    return std::make_unique<RandomPlanner>(space, objective, r.random_search, r.termination,
                                           radius);
  return std::make_unique<EvoPlanner>(space, objective, r.evo, r.termination, radius);
}

PlanResult plan(const GraspProblem& problem, const SearchSpace& space, const PlanRequest& request,
                PlanObserver* observer, const StopToken* stop) {
  const RunClock clock;
  const PlanRequest r = resolved(request, space);
  const std::unique_ptr<Objective> objective = makeObjective(r.energy, problem);
  const std::unique_ptr<Planner> planner =
      makePlanner(r, space, *objective, problem.object().max_radius);
  PlanResult result = planner->run(r.seed, observer, stop);
  if (r.final_stage.count > 0 && !result.best.empty()) {
    const RunClock final_clock;
    ThreadPool pool(r.threads);
    result.final_grasps =
        finalGraspsOf(problem, space, result.best, r.final_stage, r.seed, r.random, pool);
    result.final_seconds = final_clock.elapsed();
  }
  result.seconds = clock.elapsed();
  return result;
}

}  // namespace evograsp
