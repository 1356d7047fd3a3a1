#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/Commands.h"
#include "app/cli/ProblemArgs.h"
#include "core/Errors.h"
#include "core/grasp/FinalGrasp.h"
#include "core/planners/AnnealingPlanner.h"
#include "core/planners/GeneticPlanner.h"
#include "core/planners/ParameterJson.h"
#include "core/planners/PlanResultJson.h"
#include "core/planners/RandomPlanner.h"

namespace evograsp::cli {

namespace {

// Progress on stderr about once a second, so a long run shows it is alive.
class ProgressPrinter final : public PlanObserver {
 public:
  void onSnapshot(const PlanSnapshot& s) override {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::seconds(1)) return;
    last_ = now;
    std::cerr << "  generation " << s.generation << ", " << s.evaluations << " evaluations, best "
              << s.best_energy << ", " << s.illegal_repeats << " illegal repeats, " << s.elapsed_s
              << " s\n";
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

// "--range Tz=-250:500,Tx=-100:100": per-variable search ranges.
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
      for (const auto& r : space.ranges()) names += (names.empty() ? "" : ", ") + r.name;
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

nlohmann::json curvesJson(const PerformanceCurves& c) {
  // At most ~2000 points, evenly spread, always with the last one.
  const std::size_t n = c.best.size();
  const std::size_t step = std::max<std::size_t>(1, (n + 1999) / 2000);
  nlohmann::json j = {{"evaluations", nlohmann::json::array()},
                      {"best", nlohmann::json::array()},
                      {"online", nlohmann::json::array()},
                      {"offline", nlohmann::json::array()}};
  for (std::size_t i = 0; i < n; i += step) {
    const std::size_t k = (i + step >= n) ? n - 1 : i;
    j["evaluations"].push_back(c.evaluations[k]);
    j["best"].push_back(c.best[k]);
    j["online"].push_back(c.online[k]);
    j["offline"].push_back(c.offline[k]);
    if (k == n - 1) break;
  }
  return j;
}

}  // namespace

nlohmann::json runPlan(const CommandLine& args) {
  args.accept({"hand",     "object",      "scale",      "planner", "population",   "generations",
               "steps",    "evaluations", "time-limit", "pc",      "pm",           "alpha",
               "sampling", "mutation",    "k-sigma",    "seed",    "threads",      "energy",
               "out",      "random",      "best-size",  "range",   "target-energy"});
  const std::string planner = args.get("planner").value_or("ga");
  if (planner != "ga" && planner != "sa" && planner != "random")
    throw UsageError{"--planner must be ga, sa or random, got '" + planner + "'"};
  const std::string energy = args.get("energy").value_or("contact");
  if (energy != "contact" && energy != "final")
    throw UsageError{"--energy must be contact or final, got '" + energy + "'"};
  const std::string random_name = args.get("random").value_or("lecuyer");
  if (random_name != "lecuyer" && random_name != "xoshiro")
    throw UsageError{"--random must be lecuyer or xoshiro, got '" + random_name + "'"};
  const RandomKind random = random_name == "lecuyer" ? RandomKind::LEcuyer : RandomKind::Xoshiro;
  const long seed = args.integer("seed").value_or(1);
  if (seed < 0) throw InvalidArgument("--seed must not be negative");

  Termination termination;
  termination.max_generations = args.integer("generations").value_or(0);
  termination.max_steps = args.integer("steps").value_or(0);
  termination.max_evaluations = args.integer("evaluations").value_or(0);
  termination.time_limit_s = args.number("time-limit").value_or(0.0);
  if (const auto t = args.number("target-energy")) termination.target_energy = *t;
  if (termination.max_generations < 0 || termination.max_steps < 0 ||
      termination.max_evaluations < 0 || termination.time_limit_s < 0)
    throw InvalidArgument(
        "limits (--generations, --steps, --evaluations, --time-limit) must not "
        "be negative");
  const bool limited =
      termination.max_generations || termination.max_evaluations || termination.time_limit_s > 0;
  const int threads = static_cast<int>(args.integer("threads").value_or(1));
  const auto best_size = static_cast<std::size_t>(args.integer("best-size").value_or(20));

  const auto problem = loadProblem(args);
  SearchSpace space = problem->space();
  if (const auto ranges = args.get("range")) applyRanges(*ranges, space);
  ContactEnergyObjective contact_objective(*problem);
  FinalGraspObjective final_objective(*problem);
  Objective& objective = energy == "final" ? static_cast<Objective&>(final_objective)
                                           : static_cast<Objective&>(contact_objective);
  const double radius = problem->object().max_radius;

  nlohmann::json parameters;
  ProgressPrinter progress;
  PlanResult result;
  std::cerr << "planning with " << planner << " (seed " << seed << ")\n";
  if (planner == "ga") {
    GeneticParameters p;
    p.population = static_cast<int>(args.integer("population").value_or(p.population));
    p.crossover_probability = args.number("pc").value_or(p.crossover_probability);
    p.mutation_probability = args.number("pm").value_or(p.mutation_probability);
    p.alpha = args.number("alpha").value_or(p.alpha);
    p.sampling = parseBlxSampling(static_cast<int>(args.integer("sampling").value_or(1)));
    if (const auto m = args.get("mutation")) p.mutation = parseMutationSampling(*m);
    p.k_sigma = args.number("k-sigma").value_or(p.k_sigma);
    p.threads = threads;
    p.random = random;
    p.best_list_size = best_size;
    if (!limited) termination.max_generations = 5000;
    parameters = geneticParametersJson(p, termination.max_generations);
    GeneticPlanner ga(space, objective, p, termination, radius);
    result = ga.run(static_cast<std::uint64_t>(seed), &progress);
  } else if (planner == "sa") {
    AnnealingParameters p;
    p.random = random;
    p.best_list_size = best_size;
    parameters = {{"steps", termination.max_steps ? termination.max_steps : p.max_steps},
                  {"k0", p.k0},
                  {"t0", p.t0},
                  {"yc", p.yc},
                  {"hc", p.hc},
                  {"ydims", p.ydims},
                  {"hdims", p.hdims},
                  {"err_adj", p.error_adjust},
                  {"nbr_adj", p.neighbour_adjust}};
    AnnealingPlanner sa(space, objective, p, termination, radius);
    result = sa.run(static_cast<std::uint64_t>(seed), &progress);
  } else {
    RandomSearchParameters p;
    p.threads = threads;
    p.random = random;
    p.best_list_size = best_size;
    parameters = {
        {"samples", termination.max_evaluations ? termination.max_evaluations : p.samples}};
    RandomPlanner rp(space, objective, p, termination, radius);
    result = rp.run(static_cast<std::uint64_t>(seed), &progress);
  }
  parameters["energy"] = energy;
  parameters["random"] = random_name;
  parameters["threads"] = threads;
  parameters["time_limit"] = termination.time_limit_s;
  parameters["max_evaluations"] = termination.max_evaluations;
  nlohmann::json ranges = nlohmann::json::object();
  for (const auto& r : space.ranges()) ranges[r.name] = {r.min, r.max};
  parameters["ranges"] = ranges;

  nlohmann::json best = nlohmann::json::array();
  Eigen::VectorXd dofs(problem->hand().dofCount());
  for (const ScoredState& s : result.best) {
    space.dofValues(s.state.data(), dofs);
    best.push_back({{"energy", s.energy},
                    {"state", s.state},
                    {"pose", poseJson(space.handPose(s.state.data()))},
                    {"dofs", vectorJson(dofs)}});
  }
  nlohmann::json out = {
      {"planner", result.planner},
      {"hand", problem->hand().name},
      {"object", problem->object().name},
      {"parameters", parameters},
      {"seed", result.seed},
      {"best_energy",
       result.best.empty() ? nlohmann::json(nullptr) : nlohmann::json(result.best[0].energy)},
      {"best", best},
      {"curves", curvesJson(result.curves)}};
  writePlanCounters(result, out);
  std::cerr << "done: " << result.evaluations << " evaluations in " << result.seconds << " s, best "
            << (result.best.empty() ? 0.0 : result.best[0].energy) << "\n";
  if (const auto file = args.get("out")) {
    std::ofstream f(*file);
    if (!f) throw Error(*file + ": cannot write the plan result");
    f << out.dump(2) << "\n";
  }
  return out;
}

}  // namespace evograsp::cli
