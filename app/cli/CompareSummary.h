#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/ComparePairs.h"
#include "app/cli/CompareRun.h"

namespace evograsp::cli {

// One pair and planner over its seeds. The energy statistics are of the finished runs' best
// energies; the means of those runs too. Runs with an error count in `failed` only.
struct SummaryRow {
  std::size_t pair = 0;
  std::string planner;
  int runs = 0;                                         // rows recorded (finished or failed)
  int failed = 0;                                       // of them, with an error
  std::optional<double> mean, sd, median, best, worst;  // best energy; sd is the sample's
  std::optional<double> mean_seconds, mean_evaluations, mean_force_closure_final;
  int runs_with_force_closure = 0;  // finished runs with at least one force-closure final grasp
  // With --simulate: the fraction of force-closure final grasps that held in physics (pooled
  // over the runs), and the mean count of final grasps held per run.
  std::optional<double> physics_held_of_force_closure, mean_physics_held;
  std::string first_error;
};

// One row per pair and planner, pairs first, in the comparison's order.
std::vector<SummaryRow> summarise(const std::vector<RunRow>& rows, std::size_t pair_count,
                                  const std::vector<std::string>& planners);

// summary.csv: a header, then one line per row; absent values are empty fields.
std::string summaryCsv(const std::vector<SummaryRow>& rows, const std::vector<ModelPair>& pairs);
// The same fields as the CSV columns, absent values null.
nlohmann::json summaryRowJson(const SummaryRow& row, const ModelPair& pair);

}  // namespace evograsp::cli
