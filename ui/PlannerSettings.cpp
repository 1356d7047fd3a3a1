#include "ui/PlannerSettings.h"

#include "core/planners/ParameterJson.h"

#include "core/Errors.h"

namespace evograsp::ui {

const char* plannerName(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::Genetic:
      return "ga";
    case PlannerKind::Annealing:
      return "sa";
    case PlannerKind::Random:
      return "random";
  }
  return "ga";
}

PlannerKind parsePlannerName(const std::string& name) {
  if (name == "ga" || name == "genetic") return PlannerKind::Genetic;
  if (name == "sa" || name == "annealing") return PlannerKind::Annealing;
  if (name == "random") return PlannerKind::Random;
  throw InvalidArgument("planner must be ga, sa or random, got '" + name + "'");
}

Termination PlannerSettings::termination() const {
  Termination t;
  // Only the GA counts generations; SA's counter end is its own parameter.
  if (planner == PlannerKind::Genetic) t.max_generations = generations;
  if (planner == PlannerKind::Annealing) t.max_steps = sa_steps;
  t.max_evaluations = max_evaluations;
  t.time_limit_s = time_limit_s;
  return t;
}

nlohmann::json parametersJson(const PlannerSettings& s) {
  const GeneticParameters& p = s.genetic;
  nlohmann::json j = geneticParametersJson(p, s.generations);
  j["steps"] = s.sa_steps;
  j["energy"] = s.energy;
  j["random"] = p.random == RandomKind::LEcuyer ? "lecuyer" : "xoshiro";
  j["threads"] = s.threads;
  j["time_limit"] = s.time_limit_s;
  j["max_evaluations"] = s.max_evaluations;
  return j;
}

PlannerSettings settingsFromJson(const std::string& planner, const nlohmann::json& j,
                                 std::uint64_t seed) {
  PlannerSettings s;
  s.planner = parsePlannerName(planner);
  s.seed = seed;
  GeneticParameters& p = s.genetic;
  p.population = j.value("population", p.population);
  p.crossover_probability = j.value("pc", p.crossover_probability);
  p.mutation_probability = j.value("pm", p.mutation_probability);
  p.alpha = j.value("alpha", p.alpha);
  p.sampling = parseBlxSampling(j.value("sampling", static_cast<int>(p.sampling)));
  p.mutation = parseMutationSampling(j.value("mutation", std::string(toString(p.mutation))));
  p.k_sigma = j.value("k_sigma", p.k_sigma);
  const std::string random = j.value("random", std::string("lecuyer"));
  if (random != "lecuyer" && random != "xoshiro")
    throw InvalidArgument("parameters.random must be lecuyer or xoshiro, got '" + random + "'");
  p.random = random == "lecuyer" ? RandomKind::LEcuyer : RandomKind::Xoshiro;
  s.generations = j.value("generations", s.generations);
  s.sa_steps = j.value("steps", s.sa_steps);
  s.energy = j.value("energy", s.energy);
  s.threads = j.value("threads", s.threads);
  s.time_limit_s = j.value("time_limit", s.time_limit_s);
  s.max_evaluations = j.value("max_evaluations", s.max_evaluations);
  p.threads = s.threads;
  return s;
}

}  // namespace evograsp::ui
