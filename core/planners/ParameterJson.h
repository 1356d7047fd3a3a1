#pragma once

#include <nlohmann/json.hpp>

#include "core/planners/GeneticPlanner.h"

namespace evograsp {

// The GA's parameters under the field names of `evograsp-cli plan`'s "parameters" object, which
// sessions saved by the GUI share: one spelling for scripts to rely on.
inline nlohmann::json geneticParametersJson(const GeneticParameters& p, long generations) {
  return {{"population", p.population},
          {"pc", p.crossover_probability},
          {"pm", p.mutation_probability},
          {"alpha", p.alpha},
          {"sampling", static_cast<int>(p.sampling)},
          {"mutation", toString(p.mutation)},
          {"k_sigma", p.k_sigma},
          {"tournament_size", p.tournament_size},
          {"elitists", GeneticParameters::kElitists},
          {"generations", generations}};
}

}  // namespace evograsp
