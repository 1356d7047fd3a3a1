#include "app/cli/PlanArgs.h"

#include <algorithm>
#include <sstream>

#include "core/Errors.h"
#include "core/planners/Planning.h"

namespace evograsp::cli {

std::set<std::string> planOptionNames() {
  return {"planner",
          "population",
          "generations",
          "steps",
          "evaluations",
          "time-limit",
          "pc",
          "pm",
          "alpha",
          "sampling",
          "mutation",
          "k-sigma",
          "seed",
          "threads",
          "energy",
          "random",
          "best-size",
          "range",
          "target-energy",
          "chains",
          "epoch-steps",
          "final-grasps",
          "refine-steps",
          "chain-steps",
          "selection",
          "selection-start",
          "final-candidates",
          "late-chains",
          "neighbour-tries",
          "legal-target",
          "adapt-start"};
}

namespace {

std::string oneOf(const CommandLine& args, const std::string& option, const std::string& fallback,
                  const std::vector<std::string>& names) {
  const std::string value = args.get(option).value_or(fallback);
  if (std::find(names.begin(), names.end(), value) != names.end()) return value;
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  throw UsageError{"--" + option + " must be " + list + ", got '" + value + "'"};
}

}  // namespace

PlanRequest planRequestFromArgs(const CommandLine& args) {
  PlanRequest r;
  r.planner = oneOf(args, "planner", r.planner, plannerNames());
  r.energy = oneOf(args, "energy", r.energy, energyNames());
  const std::string random = oneOf(args, "random", "lecuyer", {"lecuyer", "xoshiro"});
  r.random = random == "lecuyer" ? RandomKind::LEcuyer : RandomKind::Xoshiro;
  const long seed = args.integer("seed").value_or(1);
  if (seed < 0) throw InvalidArgument("--seed must not be negative");
  r.seed = static_cast<std::uint64_t>(seed);

  Termination& t = r.termination;
  t.max_generations = args.integer("generations").value_or(0);
  t.max_steps = args.integer("steps").value_or(0);
  t.max_evaluations = args.integer("evaluations").value_or(0);
  t.time_limit_s = args.number("time-limit").value_or(0.0);
  if (const auto e = args.number("target-energy")) t.target_energy = *e;
  if (t.max_generations < 0 || t.max_steps < 0 || t.max_evaluations < 0 || t.time_limit_s < 0)
    throw InvalidArgument(
        "limits (--generations, --steps, --evaluations, --time-limit) must not be negative");
  r.threads = static_cast<int>(args.integer("threads").value_or(1));
  const long best_size = args.integer("best-size").value_or(20);
  if (best_size < 1) throw InvalidArgument("--best-size must be at least 1");
  r.best_list_size = static_cast<std::size_t>(best_size);
  const long finals = args.integer("final-grasps").value_or(r.final_stage.count);
  if (finals < 0) throw InvalidArgument("--final-grasps must not be negative");
  r.final_stage.count = static_cast<int>(finals);
  const long candidates = args.integer("final-candidates").value_or(0);
  if (candidates < 0) throw InvalidArgument("--final-candidates must not be negative");
  r.final_stage.candidates = static_cast<int>(candidates);
  r.final_stage.refine_steps = args.integer("refine-steps").value_or(r.final_stage.refine_steps);
  if (r.final_stage.refine_steps < 0) throw InvalidArgument("--refine-steps must not be negative");

  GeneticParameters& g = r.genetic;
  g.population = static_cast<int>(args.integer("population").value_or(g.population));
  g.crossover_probability = args.number("pc").value_or(g.crossover_probability);
  g.mutation_probability = args.number("pm").value_or(g.mutation_probability);
  g.alpha = args.number("alpha").value_or(g.alpha);
  g.sampling = parseBlxSampling(static_cast<int>(args.integer("sampling").value_or(1)));
  if (const auto m = args.get("mutation")) g.mutation = parseMutationSampling(*m);
  g.k_sigma = args.number("k-sigma").value_or(g.k_sigma);
  EvoParameters& e = r.evo;
  e.chains = static_cast<int>(args.integer("chains").value_or(e.chains));
  e.epoch_steps = args.integer("epoch-steps").value_or(e.epoch_steps);
  e.steps = args.integer("chain-steps").value_or(e.steps);
  e.selection_fraction = args.number("selection").value_or(e.selection_fraction);
  e.selection_start = args.number("selection-start").value_or(e.selection_start);
  e.late_chains = static_cast<int>(args.integer("late-chains").value_or(e.late_chains));
  e.annealing.neighbour_tries =
      static_cast<int>(args.integer("neighbour-tries").value_or(e.annealing.neighbour_tries));
  e.legal_target = args.number("legal-target").value_or(e.legal_target);
  e.adapt_start = args.number("adapt-start").value_or(e.adapt_start);
  return r;
}

void applyRanges(const std::string& spec, SearchSpace& space) {
  std::stringstream in(spec);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto eq = item.find('='), colon = item.find(':', eq == std::string::npos ? 0 : eq);
    if (eq == std::string::npos || colon == std::string::npos)
      throw UsageError{"--range expects NAME=MIN:MAX[,NAME=MIN:MAX...], got '" + item + "'"};
    const std::string name = item.substr(0, eq);
    const int index = space.indexOf(name);
    if (index < 0) {
      std::string names;
      for (const auto& v : space.ranges()) names += (names.empty() ? "" : ", ") + v.name;
      throw UsageError{"--range: unknown variable '" + name + "' (variables: " + names + ")"};
    }
    char* end = nullptr;
    const std::string lo = item.substr(eq + 1, colon - eq - 1), hi = item.substr(colon + 1);
    const double a = std::strtod(lo.c_str(), &end);
    if (end != lo.c_str() + lo.size()) throw UsageError{"--range: bad minimum '" + lo + "'"};
    const double b = std::strtod(hi.c_str(), &end);
    if (end != hi.c_str() + hi.size()) throw UsageError{"--range: bad maximum '" + hi + "'"};
    space.setRange(index, a, b);
  }
}

}  // namespace evograsp::cli
