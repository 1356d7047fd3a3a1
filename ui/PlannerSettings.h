#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "core/energy/ContactMode.h"

#include "core/planners/AnnealingPlanner.h"
#include "core/planners/GeneticPlanner.h"
#include "core/planners/PlanRequest.h"
#include "core/planners/PlanTypes.h"
#include "core/planners/RandomPlanner.h"

namespace evograsp::ui {

enum class PlannerKind { Evo, Genetic, Annealing, Random };

// "evo", "ga", "sa", "random": the names evograsp-cli uses, so sessions and CLI output agree.
const char* plannerName(PlannerKind kind);
// Throws InvalidArgument for any other name.
PlannerKind parsePlannerName(const std::string& name);

// Everything the planner dialog edits. The defaults are the thesis defaults: the GA's come from
// GeneticParameters itself so the GUI cannot drift from the engine.
struct PlannerSettings {
  PlannerKind planner = PlannerKind::Evo;
  std::string energy = "contact";  // "final" only once core/grasp provides Q_final
  // The contact energy's contacts; absent: preset when the hand has virtual contacts, else live.
  std::optional<ContactMode> contacts;
  GeneticParameters genetic;
  long sa_steps = AnnealingParameters{}.max_steps;  // SA step-counter end, as --steps
  long generations = kThesisGenerations;
  long max_evaluations = 0;  // 0 = no limit (random search: its sample count)
  double time_limit_s = 0.0;
  std::uint64_t seed = 1;
  int threads = 1;

  Termination termination() const;
  // The core request these settings stand for (what `evograsp-cli plan` would run).
  PlanRequest request() const;
};

// The "parameters" object of `evograsp-cli plan` output, with every field of every planner so a
// saved session restores the whole dialog whichever planner was chosen.
nlohmann::json parametersJson(const PlannerSettings& settings, const SearchSpace& space);
// The inverse; fields that are missing keep their thesis default. Throws InvalidArgument (or
// nlohmann::json exceptions for wrong types) naming the field.
PlannerSettings settingsFromJson(const std::string& planner, const nlohmann::json& parameters,
                                 std::uint64_t seed);

}  // namespace evograsp::ui
