#include "ui/PlannerSettings.h"

#include "core/planners/PlanJson.h"

#include "core/Errors.h"

namespace evograsp::ui {

const char* plannerName(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::Evo:
      return "evo";
    case PlannerKind::Genetic:
      return "ga";
    case PlannerKind::Annealing:
      return "sa";
    case PlannerKind::Random:
      return "random";
  }
  return "evo";
}

PlannerKind parsePlannerName(const std::string& name) {
  if (name == "evo") return PlannerKind::Evo;
  if (name == "ga" || name == "genetic") return PlannerKind::Genetic;
  if (name == "sa" || name == "annealing") return PlannerKind::Annealing;
  if (name == "random") return PlannerKind::Random;
  throw InvalidArgument("planner must be evo, ga, sa or random, got '" + name + "'");
}

Termination PlannerSettings::termination() const {
  Termination t;
  // Generations count GA generations and evo epochs; SA's counter end is its own parameter.
  if (planner == PlannerKind::Genetic || planner == PlannerKind::Evo)
    t.max_generations = generations;
  if (planner == PlannerKind::Annealing) t.max_steps = sa_steps;
  t.max_evaluations = max_evaluations;
  t.time_limit_s = time_limit_s;
  return t;
}

PlanRequest PlannerSettings::request() const {
  PlanRequest r;
  r.planner = plannerName(planner);
  r.energy = energy;
  r.genetic = genetic;
  r.annealing.max_steps = sa_steps;
  r.termination = termination();
  r.seed = seed;
  r.threads = threads;
  r.random = genetic.random;
  r.best_list_size = genetic.best_list_size;
  return r;
}

nlohmann::json parametersJson(const PlannerSettings& s, const SearchSpace& space) {
  return planParametersJson(s.request(), space, true);
}

PlannerSettings settingsFromJson(const std::string& planner, const nlohmann::json& j,
                                 std::uint64_t seed) {
  const PlanRequest r = planRequestFromJson(planner, j, seed);
  PlannerSettings s;
  s.planner = parsePlannerName(planner);
  s.energy = r.energy;
  s.genetic = r.genetic;
  s.genetic.random = r.random;
  s.genetic.threads = r.threads;
  s.sa_steps = r.annealing.max_steps;
  s.generations = j.value("generations", s.generations);
  s.max_evaluations = r.termination.max_evaluations;
  s.time_limit_s = r.termination.time_limit_s;
  s.seed = seed;
  s.threads = r.threads;
  return s;
}

}  // namespace evograsp::ui
