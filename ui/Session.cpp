#include "ui/Session.h"

#include <fstream>

#include "core/Errors.h"
#include "core/planners/PlanResultJson.h"

namespace evograsp::ui {

namespace {

nlohmann::json poseJson(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  if (q.w() < 0) q.coeffs() *= -1.0;  // the CLI's canonical sign, so poses compare equal
  const Eigen::Vector3d t = X.translation();
  return {{"t_mm", {t.x(), t.y(), t.z()}}, {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json curvesJson(const PerformanceCurves& c) {
  return {{"evaluations", c.evaluations},
          {"best", c.best},
          {"online", c.online},
          {"offline", c.offline}};
}

// JSON has no infinity; an energy that never became finite is written as null.
nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json();
}
double numberOr(const nlohmann::json& j, double fallback) {
  return j.is_number() ? j.get<double>() : fallback;
}

}  // namespace

nlohmann::json sessionJson(const Session& s, const SearchSpace& space) {
  nlohmann::json out = {{"format", "evograsp-session"},
                        {"version", 1},
                        {"hand", s.hand},
                        {"object", s.object},
                        {"planner", plannerName(s.settings.planner)},
                        {"parameters", parametersJson(s.settings)},
                        {"seed", s.settings.seed}};
  if (!s.result) return out;
  const PlanResult& r = *s.result;
  nlohmann::json best = nlohmann::json::array();
  Eigen::VectorXd dofs(space.dofCount());
  for (const ScoredState& b : r.best) {
    nlohmann::json entry = {{"energy", number(b.energy)}, {"state", b.state}};
    if (static_cast<int>(b.state.size()) == space.size()) {
      space.dofValues(b.state.data(), dofs);
      entry["pose"] = poseJson(space.handPose(b.state.data()));
      entry["dofs"] = std::vector<double>(dofs.data(), dofs.data() + dofs.size());
    }
    best.push_back(entry);
  }
  writePlanCounters(r, out);
  out["best_energy"] = r.best.empty() ? nlohmann::json() : number(r.best.front().energy);
  out["best"] = best;
  out["curves"] = curvesJson(r.curves);
  return out;
}

Session sessionFromJson(const nlohmann::json& j) {
  const auto field = [&](const char* name) -> const nlohmann::json& {
    if (!j.contains(name)) throw Error(std::string("session: missing field '") + name + "'");
    return j.at(name);
  };
  Session s;
  try {
    s.hand = field("hand").get<std::string>();
    s.object = field("object").get<std::string>();
    const auto seed = j.value("seed", std::uint64_t{1});
    s.settings = settingsFromJson(j.value("planner", std::string("ga")),
                                  j.value("parameters", nlohmann::json::object()), seed);
    if (j.contains("best")) {
      PlanResult r;
      r.planner = j.value("planner", std::string("ga"));
      r.seed = seed;
      readPlanCounters(j, r);
      for (const auto& b : j.at("best")) {
        ScoredState e;
        e.energy = numberOr(b.at("energy"), std::numeric_limits<double>::infinity());
        e.state = b.at("state").get<std::vector<double>>();
        r.best.push_back(std::move(e));
      }
      if (j.contains("curves")) {
        const auto& c = j.at("curves");
        r.curves.evaluations = c.at("evaluations").get<std::vector<long>>();
        for (const auto& [name, out] :
             {std::pair{"best", &r.curves.best}, std::pair{"online", &r.curves.online},
              std::pair{"offline", &r.curves.offline}}) {
          out->clear();
          for (const auto& v : c.at(name))
            out->push_back(numberOr(v, std::numeric_limits<double>::quiet_NaN()));
          if (out->size() != r.curves.evaluations.size())
            throw Error(std::string("session: curves.") + name +
                        " does not have one value per evaluation count");
        }
      }
      s.result = std::move(r);
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("session: ") + e.what());
  }
  return s;
}

void writeSession(const std::filesystem::path& file, const Session& session,
                  const SearchSpace& space) {
  std::ofstream out(file);
  if (!out) throw Error(file.string() + ": cannot write the session");
  out << sessionJson(session, space).dump(2) << "\n";
  if (!out) throw Error(file.string() + ": writing the session failed");
}

Session readSession(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot open the session");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": not a JSON session: " + e.what());
  }
  try {
    return sessionFromJson(j);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
}

}  // namespace evograsp::ui
