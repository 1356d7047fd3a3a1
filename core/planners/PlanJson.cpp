#include "core/planners/PlanJson.h"

#include "core/Errors.h"
#include "core/planners/ParameterJson.h"
#include "core/planners/PlanResultJson.h"

namespace evograsp {

namespace {

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}

double numberOr(const nlohmann::json& j, double fallback) {
  return j.is_number() ? j.get<double>() : fallback;
}

}  // namespace

nlohmann::json poseJson(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::Vector3d t = X.translation();
  return {{"t_mm", {t.x(), t.y(), t.z()}}, {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

std::vector<double> numbersFromJson(const nlohmann::json& j, const std::string& what) {
  if (!j.is_array()) throw InvalidArgument(what + " must be an array of numbers");
  std::vector<double> out;
  out.reserve(j.size());
  for (const auto& x : j) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw InvalidArgument(what + " holds a value that is not a finite number");
    out.push_back(x.get<double>());
  }
  return out;
}

Eigen::Isometry3d poseFromValues(const std::vector<double>& v, const std::string& what) {
  if (v.size() != 7)
    throw InvalidArgument(what + " needs 7 values 'tx ty tz qw qx qy qz', got " +
                          std::to_string(v.size()));
  for (const double x : v)
    if (!std::isfinite(x)) throw InvalidArgument(what + " has a non-finite value");
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    throw InvalidArgument(what + ": the quaternion has norm " + std::to_string(norm) +
                          ", not a unit quaternion");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
  return X;
}

Eigen::Isometry3d poseFromJson(const nlohmann::json& j) {
  if (j.is_array()) return poseFromValues(numbersFromJson(j, "pose"), "pose");
  if (!j.is_object() || !j.contains("t_mm") || !j.contains("q_wxyz"))
    throw InvalidArgument("pose must be {\"t_mm\": [x, y, z], \"q_wxyz\": [w, x, y, z]}");
  const auto t = numbersFromJson(j.at("t_mm"), "pose.t_mm");
  const auto q = numbersFromJson(j.at("q_wxyz"), "pose.q_wxyz");
  if (t.size() != 3) throw InvalidArgument("pose.t_mm needs 3 numbers");
  if (q.size() != 4) throw InvalidArgument("pose.q_wxyz needs 4 numbers");
  return poseFromValues({t[0], t[1], t[2], q[0], q[1], q[2], q[3]}, "pose");
}

nlohmann::json vectorJson(const Eigen::Ref<const Eigen::VectorXd>& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

nlohmann::json contactsJson(const std::vector<GraspContact>& contacts, const HandModel& hand) {
  nlohmann::json out = nlohmann::json::array();
  for (const GraspContact& c : contacts) {
    const Eigen::Vector3d normal = -c.normal_O;
    out.push_back({{"link", hand.links[static_cast<std::size_t>(c.link)].name},
                   {"point", {c.point_O.x(), c.point_O.y(), c.point_O.z()}},
                   {"normal", {normal.x(), normal.y(), normal.z()}},
                   {"mu", c.mu},
                   {"model", c.model == ContactModel::SoftFinger ? "soft_finger" : "point"}});
  }
  return out;
}

nlohmann::json bestListJson(const std::vector<ScoredState>& best, const SearchSpace& space) {
  nlohmann::json out = nlohmann::json::array();
  Eigen::VectorXd dofs(space.dofCount());
  for (const ScoredState& b : best) {
    nlohmann::json entry = {{"energy", number(b.energy)}, {"state", b.state}};
    if (static_cast<int>(b.state.size()) == space.size()) {
      space.dofValues(b.state.data(), dofs);
      entry["pose"] = poseJson(space.handPose(b.state.data()));
      entry["dofs"] = vectorJson(dofs);
    }
    out.push_back(entry);
  }
  return out;
}

std::vector<ScoredState> bestListFromJson(const nlohmann::json& j) {
  if (!j.is_array()) throw InvalidArgument("best must be an array");
  std::vector<ScoredState> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const nlohmann::json& b = j[i];
    const std::string where = "best[" + std::to_string(i) + "]";
    if (!b.is_object() || !b.contains("state"))
      throw InvalidArgument(where + " needs 'energy' and 'state'");
    ScoredState e;
    e.energy =
        numberOr(b.value("energy", nlohmann::json()), std::numeric_limits<double>::infinity());
    e.state = numbersFromJson(b.at("state"), where + ".state");
    out.push_back(std::move(e));
  }
  return out;
}

nlohmann::json finalGraspJson(const FinalGrasp& f, const HandModel& hand) {
  return {{"pose", poseJson(f.grasp.X_OH)},
          {"dofs", vectorJson(f.grasp.dofs)},
          // The closed posture itself: breakaway joints stop apart from their DOF.
          {"joints", vectorJson(f.grasp.joint_values)},
          {"contacts", contactsJson(f.contacts, hand)},
          {"epsilon", f.quality.epsilon},
          {"volume", f.quality.volume},
          {"force_closure", f.quality.force_closure},
          {"energy", f.energy}};
}

nlohmann::json finalGraspsJson(const std::vector<RankedFinalGrasp>& grasps, const HandModel& hand) {
  nlohmann::json out = nlohmann::json::array();
  for (const RankedFinalGrasp& g : grasps) {
    nlohmann::json entry = finalGraspJson(g.grasp, hand);
    entry["rank"] = g.rank;
    entry["best_index"] = g.best_index;
    entry["state"] = g.state;
    entry["pre_grasp_energy"] = number(g.pre_grasp_energy);
    out.push_back(entry);
  }
  return out;
}

nlohmann::json curvesJson(const PerformanceCurves& c, std::size_t max_points) {
  const std::size_t n = c.size();
  const std::size_t step =
      max_points == 0 ? 1 : std::max<std::size_t>(1, (n + max_points - 1) / max_points);
  nlohmann::json j = {{"evaluations", nlohmann::json::array()},
                      {"best", nlohmann::json::array()},
                      {"online", nlohmann::json::array()},
                      {"offline", nlohmann::json::array()}};
  for (std::size_t i = 0; i < n; i += step) {
    const std::size_t k = (i + step >= n) ? n - 1 : i;
    j["evaluations"].push_back(c.evaluations[k]);
    j["best"].push_back(number(c.best[k]));
    j["online"].push_back(number(c.online[k]));
    j["offline"].push_back(number(c.offline[k]));
    if (k == n - 1) break;
  }
  return j;
}

PerformanceCurves curvesFromJson(const nlohmann::json& c) {
  PerformanceCurves r;
  const auto evaluations = c.at("evaluations").get<std::vector<long>>();
  std::vector<double> columns[3];
  const char* names[3] = {"best", "online", "offline"};
  for (int i = 0; i < 3; ++i) {
    for (const auto& v : c.at(names[i]))
      columns[i].push_back(numberOr(v, std::numeric_limits<double>::quiet_NaN()));
    if (columns[i].size() != evaluations.size())
      throw InvalidArgument(std::string("curves.") + names[i] +
                            " does not have one value per evaluation count");
  }
  for (std::size_t k = 0; k < evaluations.size(); ++k)
    r.append({evaluations[k], columns[0][k], columns[1][k], columns[2][k]});
  return r;
}

namespace {

void annealingJson(const AnnealingParameters& p, nlohmann::json& j) {
  j["steps"] = p.max_steps;
  j["k0"] = p.k0;
  j["t0"] = p.t0;
  j["yc"] = p.yc;
  j["hc"] = p.hc;
  j["ydims"] = p.ydims;
  j["hdims"] = p.hdims;
  j["err_adj"] = p.error_adjust;
  j["nbr_adj"] = p.neighbour_adjust;
}

void evoJson(const EvoParameters& p, nlohmann::json& j) {
  j["chains"] = p.chains;
  j["chain_steps"] = p.steps;
  j["epoch_steps"] = p.epoch_steps;
  j["selection_fraction"] = p.selection_fraction;
  j["selection_start"] = p.selection_start;
  j["late_chains"] = p.late_chains;
  j["legal_target"] = p.legal_target;
  j["adapt_start"] = p.adapt_start;
  j["k_start"] = p.k_start;
  j["k_end"] = p.k_end;
}

}  // namespace

nlohmann::json planParametersJson(const PlanRequest& r, const SearchSpace& space,
                                  bool every_planner) {
  nlohmann::json j = nlohmann::json::object();
  const bool all = every_planner;
  if (all || r.planner == "ga")
    j.update(geneticParametersJson(r.genetic, r.termination.max_generations
                                                  ? r.termination.max_generations
                                                  : kThesisGenerations));
  if (all || r.planner == "sa") annealingJson(r.annealing, j);
  if (all || r.planner == "random")
    j["samples"] =
        r.termination.max_evaluations ? r.termination.max_evaluations : r.random_search.samples;
  if (all || r.planner == "evo") evoJson(r.evo, j);
  j["energy"] = r.energy;
  j["random"] = r.random == RandomKind::LEcuyer ? "lecuyer" : "xoshiro";
  j["threads"] = r.threads;
  j["time_limit"] = r.termination.time_limit_s;
  j["max_evaluations"] = r.termination.max_evaluations;
  j["best_size"] = r.best_list_size;
  j["final_grasps"] = r.final_stage.count;
  j["refine_steps"] = r.final_stage.refine_steps;
  j["final_candidates"] = finalCandidates(r.final_stage);
  nlohmann::json ranges = nlohmann::json::object();
  for (const auto& v : space.ranges()) ranges[v.name] = {v.min, v.max};
  j["ranges"] = ranges;
  return j;
}

PlanRequest planRequestFromJson(const std::string& planner, const nlohmann::json& j,
                                std::uint64_t seed) {
  PlanRequest r;
  r.planner = planner;
  r.seed = seed;
  GeneticParameters& g = r.genetic;
  g.population = j.value("population", g.population);
  g.crossover_probability = j.value("pc", g.crossover_probability);
  g.mutation_probability = j.value("pm", g.mutation_probability);
  g.alpha = j.value("alpha", g.alpha);
  g.sampling = parseBlxSampling(j.value("sampling", static_cast<int>(g.sampling)));
  g.mutation = parseMutationSampling(j.value("mutation", std::string(toString(g.mutation))));
  g.k_sigma = j.value("k_sigma", g.k_sigma);
  if (planner == "ga") r.termination.max_generations = j.value("generations", kThesisGenerations);
  AnnealingParameters& a = r.annealing;
  a.max_steps = j.value("steps", a.max_steps);
  EvoParameters& e = r.evo;
  e.chains = j.value("chains", e.chains);
  e.steps = j.value("chain_steps", e.steps);
  e.epoch_steps = j.value("epoch_steps", e.epoch_steps);
  e.selection_fraction = j.value("selection_fraction", e.selection_fraction);
  e.selection_start = j.value("selection_start", e.selection_start);
  e.late_chains = j.value("late_chains", e.late_chains);
  e.legal_target = j.value("legal_target", e.legal_target);
  e.adapt_start = j.value("adapt_start", e.adapt_start);
  e.k_start = j.value("k_start", e.k_start);
  e.k_end = j.value("k_end", e.k_end);
  r.energy = j.value("energy", r.energy);
  const std::string random = j.value("random", std::string("lecuyer"));
  if (random != "lecuyer" && random != "xoshiro")
    throw InvalidArgument("parameters.random must be lecuyer or xoshiro, got '" + random + "'");
  r.random = random == "lecuyer" ? RandomKind::LEcuyer : RandomKind::Xoshiro;
  r.threads = j.value("threads", r.threads);
  r.termination.time_limit_s = j.value("time_limit", r.termination.time_limit_s);
  r.termination.max_evaluations = j.value("max_evaluations", r.termination.max_evaluations);
  r.best_list_size = j.value("best_size", r.best_list_size);
  r.final_stage.count = j.value("final_grasps", r.final_stage.count);
  r.final_stage.refine_steps = j.value("refine_steps", r.final_stage.refine_steps);
  r.final_stage.candidates = j.value("final_candidates", r.final_stage.candidates);
  return r;
}

void writePlanResults(const PlanResult& result, const SearchSpace& space, nlohmann::json& out,
                      std::size_t max_curve_points) {
  writePlanCounters(result, out);
  out["best_energy"] =
      result.best.empty() ? nlohmann::json(nullptr) : number(result.best.front().energy);
  out["best"] = bestListJson(result.best, space);
  out["curves"] = curvesJson(result.curves, max_curve_points);
}

PlanResult planResultsFromJson(const nlohmann::json& j) {
  PlanResult r;
  try {
    readPlanCounters(j, r);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(std::string("a counter is not a number: ") + e.what());
  }
  if (j.contains("best")) r.best = bestListFromJson(j.at("best"));
  if (j.contains("curves")) r.curves = curvesFromJson(j.at("curves"));
  return r;
}

nlohmann::json planResultJson(const PlanResult& result, const PlanRequest& request,
                              const GraspProblem& problem, const SearchSpace& space) {
  nlohmann::json out = {{"planner", result.planner},
                        {"hand", problem.hand().name},
                        {"object", problem.object().name},
                        {"contact_mode", contactModeName(problem.contactMode())},
                        {"parameters", planParametersJson(request, space)},
                        {"seed", result.seed},
                        {"final_grasps", finalGraspsJson(result.final_grasps, problem.hand())},
                        {"final_seconds", result.final_seconds}};
  writePlanResults(result, space, out, 2000);
  return out;
}

}  // namespace evograsp
