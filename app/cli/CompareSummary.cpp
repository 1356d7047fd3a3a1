#include "app/cli/CompareSummary.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace evograsp::cli {

namespace {

std::optional<double> meanOf(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

void addEnergyStatistics(std::vector<double> energies, SummaryRow& s) {
  if (energies.empty()) return;
  std::sort(energies.begin(), energies.end());
  const std::size_t n = energies.size();
  s.mean = meanOf(energies);
  if (n > 1) {
    double squares = 0.0;
    for (double e : energies) squares += (e - *s.mean) * (e - *s.mean);
    s.sd = std::sqrt(squares / static_cast<double>(n - 1));
  }
  s.median = n % 2 ? energies[n / 2] : 0.5 * (energies[n / 2 - 1] + energies[n / 2]);
  s.best = energies.front();
  s.worst = energies.back();
}

SummaryRow summariseOne(const std::vector<RunRow>& rows, std::size_t pair,
                        const std::string& planner) {
  SummaryRow s;
  s.pair = pair;
  s.planner = planner;
  std::vector<double> energies, seconds, evaluations, closures, held;
  int closures_simulated = 0, closures_held = 0;
  for (const RunRow& r : rows) {
    if (r.spec.pair != pair || r.spec.planner != planner) continue;
    ++s.runs;
    if (!r.ok()) {
      ++s.failed;
      if (s.first_error.empty()) s.first_error = r.error;
      continue;
    }
    if (r.best_energy) energies.push_back(*r.best_energy);
    seconds.push_back(r.seconds);
    evaluations.push_back(static_cast<double>(r.evaluations));
    closures.push_back(r.force_closure_final);
    s.runs_with_force_closure += r.force_closure_final > 0 ? 1 : 0;
    if (r.physics_held) {
      held.push_back(*r.physics_held);
      closures_simulated += r.force_closure_final;
      closures_held += r.physics_force_closure_held;
    }
  }
  addEnergyStatistics(std::move(energies), s);
  s.mean_seconds = meanOf(seconds);
  s.mean_evaluations = meanOf(evaluations);
  s.mean_force_closure_final = meanOf(closures);
  s.mean_physics_held = meanOf(held);
  if (closures_simulated > 0)
    s.physics_held_of_force_closure = static_cast<double>(closures_held) / closures_simulated;
  return s;
}

// The CSV columns and the JSON keys, in one place so the two files cannot drift apart.
struct Column {
  const char* name;
  nlohmann::json (*value)(const SummaryRow&, const ModelPair&);
};

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nullptr;
}

const Column kColumns[] = {
    {"pair", [](const SummaryRow&, const ModelPair& p) -> nlohmann::json { return p.label(); }},
    {"hand", [](const SummaryRow&, const ModelPair& p) -> nlohmann::json { return p.hand; }},
    {"object", [](const SummaryRow&, const ModelPair& p) -> nlohmann::json { return p.object; }},
    {"planner", [](const SummaryRow& s, const ModelPair&) -> nlohmann::json { return s.planner; }},
    {"runs", [](const SummaryRow& s, const ModelPair&) -> nlohmann::json { return s.runs; }},
    {"failed", [](const SummaryRow& s, const ModelPair&) -> nlohmann::json { return s.failed; }},
    {"mean", [](const SummaryRow& s, const ModelPair&) { return opt(s.mean); }},
    {"sd", [](const SummaryRow& s, const ModelPair&) { return opt(s.sd); }},
    {"median", [](const SummaryRow& s, const ModelPair&) { return opt(s.median); }},
    {"best", [](const SummaryRow& s, const ModelPair&) { return opt(s.best); }},
    {"worst", [](const SummaryRow& s, const ModelPair&) { return opt(s.worst); }},
    {"mean_seconds", [](const SummaryRow& s, const ModelPair&) { return opt(s.mean_seconds); }},
    {"mean_evaluations",
     [](const SummaryRow& s, const ModelPair&) { return opt(s.mean_evaluations); }},
    {"mean_force_closure_final",
     [](const SummaryRow& s, const ModelPair&) { return opt(s.mean_force_closure_final); }},
    {"runs_with_force_closure",
     [](const SummaryRow& s, const ModelPair&) -> nlohmann::json {
       return s.runs_with_force_closure;
     }},
    {"physics_held_of_force_closure",
     [](const SummaryRow& s, const ModelPair&) { return opt(s.physics_held_of_force_closure); }},
    {"mean_physics_held",
     [](const SummaryRow& s, const ModelPair&) { return opt(s.mean_physics_held); }},
    {"error",
     [](const SummaryRow& s, const ModelPair&) -> nlohmann::json {
       return s.first_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.first_error);
     }},
};

std::string csvField(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    std::ostringstream out;
    out.precision(10);
    out << v.get<double>();
    return out.str();
  }
  if (!v.is_string()) return v.dump();
  const std::string text = v.get<std::string>();
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::vector<SummaryRow> summarise(const std::vector<RunRow>& rows, std::size_t pair_count,
                                  const std::vector<std::string>& planners) {
  std::vector<SummaryRow> out;
  for (std::size_t p = 0; p < pair_count; ++p)
    for (const std::string& planner : planners) out.push_back(summariseOne(rows, p, planner));
  return out;
}

std::string summaryCsv(const std::vector<SummaryRow>& rows, const std::vector<ModelPair>& pairs) {
  std::string csv;
  for (const Column& c : kColumns) csv += std::string(csv.empty() ? "" : ",") + c.name;
  csv += "\n";
  for (const SummaryRow& row : rows) {
    std::string line;
    for (const Column& c : kColumns)
      line += (&c == kColumns ? "" : ",") + csvField(c.value(row, pairs[row.pair]));
    csv += line + "\n";
  }
  return csv;
}

nlohmann::json summaryRowJson(const SummaryRow& row, const ModelPair& pair) {
  nlohmann::json j = nlohmann::json::object();
  for (const Column& c : kColumns) j[c.name] = c.value(row, pair);
  return j;
}

}  // namespace evograsp::cli
